// Per pixel made opaque in front, the length of each later part's run of the ray's samples.
#include "behind_opaque.h"

#include <algorithm>

#include "core/render/render_types.h"

namespace vs {

BehindOpaque::BehindOpaque(const Scene& scene, const VolumePtr& volume, int parts)
    : counts_(std::size_t(parts), 0) {
    // The reference mode terminates nothing early: no setup. Every other render stops a ray
    // below max(render.ert, kCompositeErt), its composites' threshold.
    if (!volume->part() || scene.render.reference) return;
    std::unique_ptr<RenderSetup> setup = make_render_setup(scene, volume);
    const glm::ivec3 dims = volume->part()->whole_dims;
    const GridSplit split = split_grid(dims, parts);
    for (const GridBox& owned : split.owned) parts_.push_back(describe_part(dims, owned, owned, {}, {}));
    setup_ = std::move(setup);
}

void BehindOpaque::before_part(int part, const Image& front, const Rect& strip) {
    if (!setup_ || strip.empty()) return;
    const VolumePart& p = parts_[std::size_t(part)];
    const float threshold = float(std::max(setup_->ert, kCompositeErt));
    std::uint64_t samples = 0;
    for (int y = 0; y < strip.height(); ++y)
        for (int x = 0; x < strip.width(); ++x) {
            if (front.transmittance[std::size_t(y) * std::size_t(front.width) + std::size_t(x)] >= threshold) continue;
            const Ray ray = setup_->camera.pixel_ray(strip.x0 + x, strip.y0 + y);
            const RayGeometry whole = ray_geometry(ray, setup_->box, setup_->step);
            samples += part_ray_geometry(ray, whole, p, setup_->spacing, setup_->step).n;
        }
    counts_[std::size_t(part)] += samples;
}

}  // namespace vs
