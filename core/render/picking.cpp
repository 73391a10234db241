// Picking by compositing one ray with the renderer's own per-sample code (shade is irrelevant
// to opacity, so no gradient volume is needed).
#include "picking.h"

#include "core/march/ray_march.h"
#include "core/march/render_setup.h"
#include "core/volume/trilinear.h"

namespace vs {

std::optional<glm::dvec3> pick_surface(const Scene& scene, double x, double y, double threshold) {
    const std::unique_ptr<RenderSetup> setup = make_render_setup(scene);
    const RenderSetup& s = *setup;
    // pixel_ray takes the pixel index and adds the half-pixel itself.
    const Ray ray = s.camera.pixel_ray(x - 0.5, y - 0.5);
    const RayGeometry g = ray_geometry(ray, s.box, s.step);
    RayState<float> st = begin_ray<float>(s, ray, g);
    const glm::dvec3 inv_spacing = 1.0 / s.spacing;
    const float stop = float(1.0 - threshold);
    for (std::uint32_t i = 0; i < g.n; ++i) {
        const glm::dvec3 p(st.position(int(i)));
        const float v = sample_trilinear(*s.volume, p * inv_spacing);
        composite_sample(s, st, int(i), v, 1.0f, s.table.lookup(v));
        if (st.trans <= stop) return s.space().world_from_grid(p);  // the setup is in grid space
    }
    return std::nullopt;
}

}  // namespace vs
