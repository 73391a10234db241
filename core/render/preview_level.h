// The progressive preview's coarse level: the volume at half resolution, sampled at twice the step.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "core/march/composite_tables.h"
#include "core/march/gradient_volume.h"
#include "core/march/render_setup.h"
#include "core/march/skip_grid.h"

namespace vs {

// What the preview keeps per volume (RenderCachesImpl::preview_level): the half-resolution
// volume, its gradients and block ranges, and composite tables for the preview's step.
struct PreviewLevel {
    std::shared_ptr<const Volume> volume;
    std::unique_ptr<GradientVolume> grad;
    std::unique_ptr<BlockRanges> ranges;
    CompositeTables tables;  // rebuilt when their key changes

    // What it holds: the voxels, the gradients' cells (if it keeps them) and the block ranges.
    std::size_t bytes() const;

    // Volumes of at least this many voxels get one: below it the full-resolution preview is
    // already quick (a few ms at 512^2), and exact.
    static constexpr std::uint64_t kMinVoxels = std::uint64_t(1) << 21;  // 128^3
    // Nor above this: building it reads every voxel once more when the volume is first drawn
    // (about 0.1 s per 2^27 voxels here), and big volumes are drawn from the cache's base level.
    static constexpr std::uint64_t kMaxVoxels = std::uint64_t(1) << 28;
    // Whether `volume` gets a preview level: between the bounds above, every axis at least
    // 2 * BlockRanges::kBlock voxels, the voxels held here and not a part of a larger grid.
    static bool worth_building(const Volume& volume);
};

// The setup of one frame's preview: the frame's setup sampling the half-resolution volume at
// twice its step. The box, camera, matte, maps and voxel step dt0 are the frame's (so the
// rays, seeds, cut and opacity per unit length are too); only where the samples fall and how
// far apart changes: a coarse voxel i lies at fine voxel 2i + 0.5, so voxel coordinates are the
// fine ones halved, less a quarter. Empty where the frame cannot use one: labels (their map is
// on the fine grid), a part of a data-parallel render, seeds with their own maps (their tables
// are built for the frame's step), or no preview level for the volume.
std::optional<RenderSetup> preview_setup(const RenderSetup& frame, const PreviewLevel* level);

}  // namespace vs
