// Pixels sampled from the volume without the cache: the reference mode's, and the fast path's.
#pragma once

#include <cstdint>

#include "core/march/fresh_march.h"
#include "core/march/ray_march.h"
#include "core/render/frame.h"

namespace vs {

inline glm::vec4 reference_pixel(Frame& f, int x, int y) {
    const RenderSetup& s = *f.setup;
    const Ray ray = s.camera.pixel_ray(x, y);
    const RayGeometry g = s.ray_geometry(ray);
    if (g.n == 0) return f.empty_pixel();
    auto exact = [&](double v) { return glm::dvec4(s.colour(v), s.opacity(v)); };
    f.counters.add(1, g.n, g.n);
    return march_reference<double>(s, f.grad, ray, g, exact);
}

// The ray of geometry `g` sampled fresh under setup `s` (the frame's or its preview's), with
// early termination and, given a skip grid, empty-space skipping; counted in the frame's tallies.
inline glm::vec4 fresh_ray(Frame& f, const RenderSetup& s, const GradientVolume& grad, const CompositeTables& tables,
                           const SkipGrid* skip, const Ray& ray, const RayGeometry& g) {
    if (g.n == 0) return f.empty_pixel();
    std::uint32_t taken = 0;
    const glm::vec4 c = march_fresh_lanes(s, grad, ray, g, tables, f.composite_ert(), skip, taken);
    f.counters.add(1, taken, taken);
    return c;
}

// With early termination, and empty-space skipping where the frame prepared its skip grid;
// needs the frame's tables.
inline glm::vec4 fresh_ray(Frame& f, const Ray& ray, const RayGeometry& g) {
    return fresh_ray(f, *f.setup, f.grad, *f.tables, f.skip.get(), ray, g);
}

inline glm::vec4 fresh_pixel(Frame& f, int x, int y) {
    const Ray ray = f.setup->camera.pixel_ray(x, y);
    return fresh_ray(f, ray, f.setup->ray_geometry(ray));
}

// A pixel of the progressive preview: from the frame's preview level where prepare_preview set
// one (the same rays through the half-resolution volume at twice the step), else fresh.
inline glm::vec4 preview_pixel(Frame& f, int x, int y) {
    if (!f.preview) return fresh_pixel(f, x, y);
    const RenderSetup& s = *f.preview;
    const Ray ray = s.camera.pixel_ray(x, y);
    const PreviewLevel& level = *f.preview_level;
    return fresh_ray(f, s, *level.grad, level.tables, f.preview_skip.get(), ray, s.ray_geometry(ray));
}

}  // namespace vs
