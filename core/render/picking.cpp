// Picking by compositing one ray with the renderer's own per-sample code (shade is irrelevant
// to opacity, so no gradient volume is needed).
#include "picking.h"

#include <stdexcept>
#include <string>

#include "core/march/ray_march.h"
#include "core/march/render_setup.h"
#include "core/volume/trilinear.h"

namespace vs {
namespace {

// The pixel ray of image point (x, y) and where it meets the whole data box (a part's setup
// too: its box is the whole grid's), so every part walks the samples one process walks.
struct PickRay {
    Ray ray;
    RayGeometry g;
};
PickRay pick_ray(const RenderSetup& s, double x, double y) {
    // pixel_ray takes the pixel index and adds the half-pixel itself.
    const Ray ray = s.camera.pixel_ray(x - 0.5, y - 0.5);
    return {ray, vs::ray_geometry(ray, s.box, s.step)};
}

// Composites the ray's `values` (one per sample) with the renderer's own per-sample code;
// `stop(trans)` after each sample ends the walk by returning true. Returns the point it
// stopped at, or nullopt at the ray's end.
template <class Stop>
std::optional<glm::dvec3> walk_ray(const RenderSetup& s, double x, double y, const std::vector<float>& values,
                                   Stop stop) {
    const PickRay r = pick_ray(s, x, y);
    if (values.size() != r.g.n)
        throw std::invalid_argument("a pick was given " + std::to_string(values.size()) + " ray samples for a ray of " +
                                    std::to_string(r.g.n));
    RayState<float> st = begin_ray<float>(s, r.ray, r.g);
    const glm::dvec3 inv_spacing = 1.0 / s.spacing;
    for (std::uint32_t i = 0; i < r.g.n; ++i) {
        const glm::dvec3 p(st.position(int(i)));
        const float v = values[i];
        LabelMix labels;
        if (s.labels) labels = label_mix_at<double>(*s.labels->map, p * inv_spacing - glm::dvec3(s.voxel_offset));
        composite_sample(s, st, int(i), v, 1.0f, s.table.lookup(v), s.labels ? &labels : nullptr);
        if (stop(st.trans)) return s.space().world_from_grid(p);  // the setup is in grid space
    }
    return std::nullopt;
}

// `labels` if they can be drawn over `volume`, else none: a pick never fails on a label map the
// render would refuse.
const LabelLayer* drawable(const LabelLayer* labels, const Volume& volume) {
    return labels && label_layer_problem(*labels, volume).empty() ? labels : nullptr;
}

std::unique_ptr<RenderSetup> pick_setup(const Scene& scene, const VolumePtr& volume, const LabelLayer* labels) {
    return make_render_setup(scene, volume, nullptr, drawable(labels, *volume));
}

std::vector<float> ray_values(const RenderSetup& s, double x, double y) {
    const PickRay r = pick_ray(s, x, y);
    std::vector<float> values(r.g.n, 0.0f);
    const RayState<float> st = begin_ray<float>(s, r.ray, r.g);
    const glm::dvec3 inv_spacing = 1.0 / s.spacing;
    for (std::uint32_t i = 0; i < r.g.n; ++i) {
        if (s.part && !part_owns_sample(r.ray, r.g, *s.part, s.spacing, s.step, i)) continue;
        const glm::dvec3 p(st.position(int(i)));
        // Subtracting a part's integral offset is exact: a part samples as the whole does.
        values[i] = sample_trilinear(*s.volume, p * inv_spacing - glm::dvec3(s.voxel_offset));
    }
    return values;
}

std::optional<glm::dvec3> surface_along(const RenderSetup& s, double x, double y, const std::vector<float>& values,
                                        double threshold) {
    const float stop = float(1.0 - threshold);
    return walk_ray(s, x, y, values, [&](float trans) { return trans <= stop; });
}

std::optional<glm::dvec3> displayed_surface_along(const RenderSetup& s, double x, double y,
                                                  const std::vector<float>& values, double fraction, double min_alpha) {
    float final_trans = 1.0f;
    walk_ray(s, x, y, values, [&](float trans) {
        final_trans = trans;
        return false;
    });
    const double alpha = 1.0 - double(final_trans);
    if (alpha < min_alpha) return std::nullopt;
    const float stop = float(1.0 - fraction * alpha);
    return walk_ray(s, x, y, values, [&](float trans) { return trans <= stop; });
}

}  // namespace

std::vector<float> pick_ray_values(const Scene& scene, const VolumePtr& volume, double x, double y) {
    return ray_values(*pick_setup(scene, volume, nullptr), x, y);
}

std::optional<glm::dvec3> pick_surface(const Scene& scene, const VolumePtr& volume, double x, double y,
                                        double threshold, const LabelLayer* labels) {
    const std::unique_ptr<RenderSetup> setup = pick_setup(scene, volume, labels);
    return surface_along(*setup, x, y, ray_values(*setup, x, y), threshold);
}

std::optional<glm::dvec3> pick_displayed_surface(const Scene& scene, const VolumePtr& volume, double x, double y,
                                                 double fraction, double min_alpha, const LabelLayer* labels) {
    const std::unique_ptr<RenderSetup> setup = pick_setup(scene, volume, labels);
    return displayed_surface_along(*setup, x, y, ray_values(*setup, x, y), fraction, min_alpha);
}

std::optional<glm::dvec3> pick_surface_along(const Scene& scene, const VolumePtr& volume, double x, double y,
                                              const std::vector<float>& values, double threshold) {
    return surface_along(*pick_setup(scene, volume, nullptr), x, y, values, threshold);
}

std::optional<glm::dvec3> pick_displayed_surface_along(const Scene& scene, const VolumePtr& volume, double x, double y,
                                                       const std::vector<float>& values, double fraction,
                                                       double min_alpha) {
    return displayed_surface_along(*pick_setup(scene, volume, nullptr), x, y, values, fraction, min_alpha);
}

}  // namespace vs
