// What a render reports: its image, its statistics and each progressive level as it finishes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/util/image.h"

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

// How a render may run, apart from what it shows. The explorer renders camera drags with
// `use_cache` off: a drag's frames are thrown away at once, so filling a cache for them would
// only slow them down. Off means the same as the scene's render.cache off.
struct RenderPolicy {
    bool use_cache = true;
};

}  // namespace vs
