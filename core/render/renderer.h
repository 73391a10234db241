// The renderer: a pure function of a scene plus caches, choosing fresh, re-composite or overlay.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/render/render_types.h"
#include "core/scene/scene.h"
#include "core/util/cancel.h"
#include "core/volume/volume.h"

namespace vs {

class RenderCachesImpl;
class SampleCache;
struct CompletionStats;

// What survives between renders: gradient volume, sample cache, the last image for overlays.
// One RenderCaches serves one render at a time.
class RenderCaches {
public:
    RenderCaches();
    ~RenderCaches();
    RenderCaches(const RenderCaches&) = delete;
    RenderCaches& operator=(const RenderCaches&) = delete;
    std::size_t sample_cache_bytes() const;
    // The sample cache as the last render left it, to be read only (tests check what a walk
    // stored in it).
    const SampleCache& sample_cache() const;
    void clear();

private:
    // What the caches hold, and when it is valid, is the renderer's business alone.
    friend RenderResult render(const Scene&, const VolumePtr&, RenderCaches&, const CancelToken&, const LevelCallback&,
                               const RenderPolicy&);
    friend CompletionStats complete_sample_cache(const Scene&, const VolumePtr&, RenderCaches&, const CancelToken&,
                                                 const RenderPolicy&);
    RenderCachesImpl& impl() { return *impl_; }
    std::unique_ptr<RenderCachesImpl> impl_;
};

// Renders `scene` over `volume`, the volume its settings name (load_scene_volume). Throws
// RenderCancelled when `cancel` fires, and SceneError for a scene that fails validation or a
// null volume.
RenderResult render(const Scene& scene, const VolumePtr& volume, RenderCaches& caches, const CancelToken& cancel,
                    const LevelCallback& on_level = {}, const RenderPolicy& policy = {});

// Convenience for tests and tools: a one-off render with fresh caches.
RenderResult render_once(const Scene& scene, const VolumePtr& volume);

}  // namespace vs
