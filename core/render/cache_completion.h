// Idle-time completion of the lazy sample cache: sampling, after a final image, what that image did not need.
#pragma once

#include <cstdint>

#include "core/render/renderer.h"

namespace vs {

struct CompletionStats {
    double ms = 0.0;
    std::uint64_t samples = 0;  // samples taken and stored
    bool completed = false;     // every chunk of every cached ray is now sampled
};

// The first image of a view stays lazy (core/README.md, Sample cache): it samples only what it
// needs. Called while nothing else is asked of the renderer, this samples and stores every
// chunk of every cached ray that the last render over `caches` left unsampled (behind opaque
// material, in value ranges transparent now), in parallel, so that a later edit revealing them
// is a re-composite. It stays inside the cache's budget (the cache was sized for every chunk)
// and returns at once, leaving every ray consistent, when `cancel` fires. A no-op unless the
// caches hold a complete sample cache for `scene` over `volume` (and `policy.labels`, the
// label map the render drew).
CompletionStats complete_sample_cache(const Scene& scene, const VolumePtr& volume, RenderCaches& caches,
                                      const CancelToken& cancel, const RenderPolicy& policy = {});

}  // namespace vs
