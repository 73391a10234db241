// When a volume gets a preview level, and the frame setup that samples it.
#include "core/render/preview_level.h"

namespace vs {

bool PreviewLevel::worth_building(const Volume& volume) {
    const std::uint64_t n = volume.voxel_count();
    const glm::ivec3 d = volume.dims();
    const int shortest = std::min(d.x, std::min(d.y, d.z));
    return volume.holds_voxels() && !volume.part() && n >= kMinVoxels && n <= kMaxVoxels &&
           shortest >= 2 * BlockRanges::kBlock;
}

std::size_t PreviewLevel::bytes() const {
    return (volume ? volume->voxels().bytes() : 0) + (grad ? grad->bytes() : 0) + (ranges ? ranges->bytes() : 0);
}

std::optional<RenderSetup> preview_setup(const RenderSetup& frame, const PreviewLevel* level) {
    if (!level || frame.labels || frame.part || frame.reference) return std::nullopt;
    for (const auto& own : frame.seed_maps.of_seed)
        if (own) return std::nullopt;
    RenderSetup s = frame;
    s.spacing = level->volume->spacing();
    s.voxel_offset = glm::vec3(0.25f);
    s.step = 2.0 * frame.step;
    s.step_voxels = 2.0 * frame.step_voxels;
    return s;
}

}  // namespace vs
