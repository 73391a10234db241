// The samples a rank marched on pixels the ranks in front of it had already made opaque: counted while a strip is composited, from the partial images and the split alone.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/march/render_setup.h"
#include "core/parallel/volume_parts.h"
#include "core/util/image.h"

namespace vs {

// For one composite of a frame: per part (rank) of the split of `volume`'s whole grid, the
// samples that part's march holds on the rays of the pixels where the parts before it in
// visibility order had already brought the transmittance below the scene's termination
// threshold, where one process would have stopped. Those are what passing a front-to-back
// opacity bound to later ranks could save. The count needs no bytes beyond the partial images:
// which samples of a ray a part owns follows from the camera and the split (part_ray_geometry),
// so it counts a full march of the part's run of the ray, an upper bound of what the rank
// sampled there (empty-space skipping and its own termination take fewer).
class BehindOpaque {
public:
    BehindOpaque(const Scene& scene, const VolumePtr& volume, int parts);

    // Before `part` is composited behind `front` (the strip so far, whose pixel (0, 0) is the
    // frame's (strip.x0, strip.y0)): counts its samples on the pixels `front` made opaque.
    void before_part(int part, const Image& front, const Rect& strip);

    // Per part, the samples counted so far.
    const std::vector<std::uint64_t>& counts() const { return counts_; }

private:
    std::unique_ptr<RenderSetup> setup_;  // null: the scene never terminates early
    std::vector<VolumePart> parts_;
    std::vector<std::uint64_t> counts_;
};

}  // namespace vs
