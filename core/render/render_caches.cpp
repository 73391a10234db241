// The gradient volume cache and the RenderCaches handle.
#include "render_caches.h"

#include "core/render/renderer.h"
#include "core/volume/half_resolution.h"

namespace vs {

const GradientVolume& RenderCachesImpl::gradient(const Volume& volume, GradientMethod method, GradientStorage storage) {
    if (!gradient_ || gradient_volume_id_ != volume.id() || gradient_method_ != method || gradient_storage_ != storage) {
        gradient_.reset();  // the old cells go first
        gradient_ = std::make_unique<GradientVolume>(volume, method, storage);
        gradient_volume_id_ = volume.id();
        gradient_method_ = method;
        gradient_storage_ = storage;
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

PreviewLevel* RenderCachesImpl::preview_level(const Volume& volume, GradientMethod method, GradientStorage storage) {
    if (!PreviewLevel::worth_building(volume)) {
        preview_.reset();  // another volume's level is not kept beside this one
        return nullptr;
    }
    if (!preview_ || preview_volume_id_ != volume.id() || preview_method_ != method || preview_storage_ != storage) {
        preview_.reset();
        auto level = std::make_unique<PreviewLevel>();
        level->volume = half_resolution(volume);
        level->grad = std::make_unique<GradientVolume>(*level->volume, method, storage);
        level->ranges = std::make_unique<BlockRanges>(*level->volume);
        preview_ = std::move(level);
        preview_volume_id_ = volume.id();
        preview_method_ = method;
        preview_storage_ = storage;
    }
    return preview_.get();
}

RenderCaches::RenderCaches() : impl_(std::make_unique<RenderCachesImpl>()) {}
RenderCaches::~RenderCaches() = default;
std::size_t RenderCaches::sample_cache_bytes() const {
    return impl_->samples.complete ? impl_->samples.bytes() : 0;
}
const SampleCache& RenderCaches::sample_cache() const { return impl_->samples; }
void RenderCaches::clear() {
    // The old caches go first, so their blocks are free for the new ones to reuse warm.
    impl_.reset();
    impl_ = std::make_unique<RenderCachesImpl>();
}

}  // namespace vs
