// Picking by compositing one ray with the renderer's own per-sample code (shade is irrelevant
// to opacity, so no gradient volume is needed).
#include "picking.h"

#include "core/march/ray_march.h"
#include "core/march/render_setup.h"
#include "core/volume/trilinear.h"

namespace vs {
namespace {

// Composites the ray of pixel (x, y) sample by sample; `stop(p, trans)` after each sample ends
// the walk by returning true. Returns the point it stopped at, or nullopt at the ray's end.
template <class Stop>
std::optional<glm::dvec3> walk_ray(const RenderSetup& s, double x, double y, Stop stop) {
    // pixel_ray takes the pixel index and adds the half-pixel itself.
    const Ray ray = s.camera.pixel_ray(x - 0.5, y - 0.5);
    const RayGeometry g = s.ray_geometry(ray);
    RayState<float> st = begin_ray<float>(s, ray, g);
    const glm::dvec3 inv_spacing = 1.0 / s.spacing;
    for (std::uint32_t i = 0; i < g.n; ++i) {
        const glm::dvec3 p(st.position(int(i)));
        const glm::dvec3 q = p * inv_spacing - glm::dvec3(s.voxel_offset);
        const float v = sample_trilinear(*s.volume, q);
        LabelMix labels;
        if (s.labels) labels = label_mix_at<double>(*s.labels->map, q);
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

}  // namespace

std::optional<glm::dvec3> pick_surface(const Scene& scene, const VolumePtr& volume, double x, double y,
                                        double threshold, const LabelLayer* labels) {
    const std::unique_ptr<RenderSetup> setup = make_render_setup(scene, volume, nullptr, drawable(labels, *volume));
    const float stop = float(1.0 - threshold);
    return walk_ray(*setup, x, y, [&](float trans) { return trans <= stop; });
}

std::optional<glm::dvec3> pick_displayed_surface(const Scene& scene, const VolumePtr& volume, double x, double y,
                                                 double fraction, double min_alpha, const LabelLayer* labels) {
    const std::unique_ptr<RenderSetup> setup = make_render_setup(scene, volume, nullptr, drawable(labels, *volume));
    float final_trans = 1.0f;
    walk_ray(*setup, x, y, [&](float trans) {
        final_trans = trans;
        return false;
    });
    const double alpha = 1.0 - double(final_trans);
    if (alpha < min_alpha) return std::nullopt;
    const float stop = float(1.0 - fraction * alpha);
    return walk_ray(*setup, x, y, [&](float trans) { return trans <= stop; });
}

}  // namespace vs
