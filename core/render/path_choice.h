// Which path a frame takes, decided from its keys and from what the frames before it left.
#pragma once

#include <vector>

#include "core/cache/cache_keys.h"
#include "core/render/render_types.h"
#include "core/scene/scene.h"
#include "core/util/image.h"

namespace vs {

// What a frame's samples depend on, and what its composite depends on beyond them.
struct FrameKeys {
    SampleKey samples;
    CompositeKey composite;
};
// `labels`: the label map drawn with the volume (RenderPolicy::labels), or null.
FrameKeys frame_keys(const Scene& scene, const Volume& volume, const LabelLayer* labels = nullptr);

// The last finished composite, for overlays: valid while its sample cache and composite key
// still hold; `seeds` are the seeds it was composited with.
struct LastFrame {
    bool valid = false;
    FrameKeys keys;
    std::vector<Seed> seeds;
    Image image;
};

// The path of a frame of `scene` whose keys are `now`. `use_cache`: the frame may use the sample
// cache (the scene's render.cache and the policy's); `cached`: the key of the complete sample
// cache, null when there is none. Fresh means sampled from the volume, which fills the cache
// where the frame may use one.
RenderPath choose_path(const Scene& scene, bool use_cache, const SampleKey* cached, const LastFrame& last,
                       const FrameKeys& now);

}  // namespace vs
