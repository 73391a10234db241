// Screen bounds of seed spheres and the per-pixel ray-sphere test that builds the overlay mask.
#include "overlay_region.h"

#include <cmath>

#include "core/util/parallel_for.h"

namespace vs {

Rect sphere_screen_bounds(const Camera& camera, glm::dvec3 c, double r, int w, int h) {
    const Rect all{0, 0, w, h};
    if (!(r > 0.0)) return {};
    if (std::isinf(r)) return all;
    // The corners of the sphere's bounding cube project to a box holding the sphere's image.
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p = c + r * glm::dvec3(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
        double x, y;
        if (!camera.project(p, x, y)) return all;
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
    }
    auto clampi = [](double v, int hi) { return int(std::clamp(v, 0.0, double(hi))); };
    return {clampi(std::floor(x0) - 1, w), clampi(std::floor(y0) - 1, h), clampi(std::ceil(x1) + 2, w),
            clampi(std::ceil(y1) + 2, h)};
}

PixelMask overlay_mask(const RenderSetup& s, const SampleCache& cache, const std::vector<Seed>& changed) {
    const int w = cache.width, h = cache.height;
    PixelMask mask;
    mask.width = w;
    mask.bits.assign(std::size_t(w) * h, 0);
    Rect bounds;
    for (const Seed& world_seed : changed) {
        // The scene's seeds are in world space, the setup's camera in grid space.
        const Seed seed{s.space().grid_from_world(world_seed.position), world_seed.radius};
        const Rect r = sphere_screen_bounds(s.camera, seed.position, seed.radius, w, h);
        if (r.empty()) continue;
        bounds = bounds.united(r);
        parallel_for(r.y0, r.y1, [&](int y) {
            for (int x = r.x0; x < r.x1; ++x) {
                // Base-level-only caches: pixels off the cached grid are re-sampled there, so
                // the same test on their own ray geometry is what matters.
                const Ray ray = s.camera.pixel_ray(x, y);
                double a, b;
                if (!ray_sphere_interval(ray, seed.position, seed.radius, a, b)) continue;
                // One step of margin, as begin_ray allows when it builds the seed span.
                double t0, t1;
                if (cache.has_pixel(x, y)) {
                    const RayGeometry& g = cache.geometry(x, y);
                    if (g.n == 0) continue;
                    t0 = double(g.t_in);
                    t1 = double(g.t_out);
                } else if (!clip_ray(ray, s.box, t0, t1)) {
                    continue;
                }
                if (b >= t0 - s.step && a <= t1 + s.step) mask.bits[std::size_t(y) * w + x] = 1;
            }
        });
    }
    mask.bounds = bounds;
    return mask;
}

}  // namespace vs
