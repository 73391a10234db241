// The gradient volume cache and the RenderCaches handle.
#include "render_caches.h"

#include "core/io/brick_cache.h"
#include "core/render/renderer.h"

namespace vs {

const GradientVolume& RenderCachesImpl::gradient(const Volume& volume, GradientMethod method, GradientStorage storage,
                                                BrickLayout bricks) {
    if (!gradient_ || gradient_volume_id_ != volume.id() || gradient_method_ != method || gradient_storage_ != storage ||
        gradient_bricks_ != bricks) {
        gradient_.reset();  // the old cells go first
        // Resolved once here, so that the bricks follow the storage actually chosen.
        const GradientStorage resolved = GradientVolume::resolve_storage(storage, volume.voxel_count());
        std::shared_ptr<const VoxelBricks> use;
        if (GradientVolume::wants_bricks(bricks, resolved, method)) {
            if (!bricks_ || bricks_volume_id_ != volume.id()) {
                bricks_.reset();
                // Mapped voxels: from the brick cache file, written on first use (core/README.md,
                // Volumes); voxels in memory: bricks in memory.
                io::CachedBricks cached = io::cached_bricks(volume, io::brick_cache_folder());
                bricks_note_ = std::move(cached.note);
                bricks_ = std::make_shared<const VoxelBricks>(std::move(cached.bricks));
                bricks_volume_id_ = volume.id();
            }
            use = bricks_;
        } else {
            bricks_.reset();  // not read: their memory goes
        }
        gradient_ = std::make_unique<GradientVolume>(volume, method, resolved, use);
        gradient_volume_id_ = volume.id();
        gradient_method_ = method;
        gradient_storage_ = storage;
        gradient_bricks_ = bricks;
    }
    return *gradient_;
}

const BlockRanges& RenderCachesImpl::block_ranges(const Volume& volume) {
    if (!ranges_ || ranges_volume_id_ != volume.id()) {
        ranges_ = std::make_unique<BlockRanges>(volume);
        ranges_volume_id_ = volume.id();
    }
    return *ranges_;
}

RenderCaches::RenderCaches() : impl_(std::make_unique<RenderCachesImpl>()) {}
RenderCaches::~RenderCaches() = default;
std::size_t RenderCaches::sample_cache_bytes() const {
    return impl_->samples.complete ? impl_->samples.bytes() : 0;
}
const std::string& RenderCaches::bricks_note() const { return impl_->bricks_note(); }
void RenderCaches::clear() {
    // The old caches go first, so their blocks are free for the new ones to reuse warm.
    impl_.reset();
    impl_ = std::make_unique<RenderCachesImpl>();
}

}  // namespace vs
