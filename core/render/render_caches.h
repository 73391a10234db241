// What the renderer keeps between frames, each piece under a key of all its inputs.
#pragma once

#include <cstdint>
#include <memory>

#include "core/cache/sample_cache.h"
#include "core/march/composite_tables.h"
#include "core/march/gradient_volume.h"
#include "core/march/seed_maps.h"
#include "core/march/shade_table.h"
#include "core/march/skip_grid.h"
#include "core/render/path_choice.h"
#include "core/render/preview_level.h"

namespace vs {

class RenderCachesImpl {
public:
    // The gradient volume for (volume, method, storage), built on first use. Keyed on the
    // storage asked for, so "auto" decides once per volume rather than with every render's
    // free memory.
    const GradientVolume& gradient(const Volume& volume, GradientMethod method, GradientStorage storage);

    // The block value ranges of a volume, built on first use.
    const BlockRanges& block_ranges(const Volume& volume);
    // The progressive preview's level of a volume, built on first use with the gradients' method
    // and storage, or null where the volume gets none (PreviewLevel::worth_building).
    PreviewLevel* preview_level(const Volume& volume, GradientMethod method, GradientStorage storage);
    // What the preview level kept now holds (0 when none is).
    std::size_t preview_level_bytes() const { return preview_ ? preview_->bytes() : 0; }

    SampleCache samples;
    CompositeTables tables;  // for the current maps; rebuilt when tables.key changes
    ShadeTable shade_table;  // for the current lighting and view direction; rebuilt when its key changes
    SeedMapsCache seed_maps;  // the last frame's seeds' own classifications

    LastFrame last;  // for overlays and unchanged frames

private:
    std::uint64_t gradient_volume_id_ = 0;
    GradientMethod gradient_method_ = GradientMethod::central;
    GradientStorage gradient_storage_ = GradientStorage::automatic;
    std::unique_ptr<GradientVolume> gradient_;
    std::uint64_t ranges_volume_id_ = 0;
    std::unique_ptr<BlockRanges> ranges_;
    std::uint64_t preview_volume_id_ = 0;
    GradientMethod preview_method_ = GradientMethod::central;
    GradientStorage preview_storage_ = GradientStorage::automatic;
    std::unique_ptr<PreviewLevel> preview_;
};

}  // namespace vs
