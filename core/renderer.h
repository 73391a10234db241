// The renderer: a pure function of a scene plus caches, choosing fresh, re-composite or overlay.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/image.h"
#include "core/scene.h"

namespace vs {

struct LevelReport {
    int stride = 1;     // 4, 2, 1: the progressive level just finished
    double ms = 0.0;    // time since the render started
    Rect dirty;         // the part of the image that changed
};

struct RenderStats {
    std::string path;               // fresh, recomposite, overlay, unchanged, reference
    double ms = 0.0;
    std::uint64_t rays = 0;         // rays that met the volume
    std::uint64_t samples = 0;      // samples taken fresh (trilinear + shading)
    std::uint64_t samples_visited = 0;  // samples composited (fresh or from the cache)
    std::uint64_t pixels_recomputed = 0;
    std::size_t cache_bytes = 0;
    int cache_stride = 0;           // 0 no cache, 1 full, 4 base level only (over budget)
    std::vector<LevelReport> levels;
};

struct RenderResult {
    Image image;
    RenderStats stats;
};

// Called after each progressive level with the image so far (owned by the renderer: copy what
// you keep) and what changed.
using LevelCallback = std::function<void(const Image&, const LevelReport&)>;

class RenderCachesImpl;

// What survives between renders: gradient volume, sample cache, the last image for overlays.
// One RenderCaches serves one render at a time.
class RenderCaches {
public:
    RenderCaches();
    ~RenderCaches();
    RenderCaches(const RenderCaches&) = delete;
    RenderCaches& operator=(const RenderCaches&) = delete;
    std::size_t sample_cache_bytes() const;
    void clear();
    RenderCachesImpl& impl() { return *impl_; }

private:
    std::unique_ptr<RenderCachesImpl> impl_;
};

// Renders `scene` (validated, volume loaded). Throws RenderCancelled when `cancel` fires, and
// SceneError for a scene that fails validation.
RenderResult render(const Scene& scene, RenderCaches& caches, const CancelToken& cancel,
                    const LevelCallback& on_level = {});

// Convenience for tests and tools: a one-off render with fresh caches.
RenderResult render_once(const Scene& scene);

}  // namespace vs
