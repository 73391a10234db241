// Pixels composited from the lazy sample cache: one walk for fills, re-composites and overlays alike.
#pragma once

#include <cstddef>

#include "core/cache/sample_cache.h"
#include "core/render/cached_walk.h"
#include "core/render/frame.h"
#include "core/render/fresh_pixels.h"
#include "core/render/pixel_scheduler.h"

namespace vs {

// f(null pointer of the cache's sample type): picks the walk for the cache's value width.
template <class F>
decltype(auto) with_sample_type(const SampleCache& cache, F&& f) {
    return cache.value_bits == 8 ? f(static_cast<const CachedSample8*>(nullptr))
                                 : f(static_cast<const CachedSample16*>(nullptr));
}

// The walk of cached ray r (CachedWalk) for the cache's sample type.
template <class Sample>
glm::vec4 composite_cached(Frame& f, const Sample*, const Ray& ray, std::size_t r) {
    CachedRay cached(f, ray, r);
    return CachedWalk<Sample>(cached).run();
}

// An overlay's rays are short walks (from the kept prefix through the seed span, then stored
// chunk composites), so each waited on its first chunks' memory: the next pixel of the row,
// when this thread shades it too (same tile), starts fetching them while this ray is walked
// (an overlay took 8-15% less CPU time on Marschner-Lobb 256^3 at 512^2). Full re-composites walk long
// enough rays that the same prefetch measured 3-5% slower there.
inline void prefetch_next_overlay_ray(const SampleCache& cache, int x, std::size_t r) {
    constexpr int kStartChunks = 3;
    if (cache.stride == 1 && (x + 1) % kRenderTile != 0 && x + 1 < cache.width)
        cache.prefetch_ray_start(r + 1, kStartChunks);
}

// A pixel from the cache (sampling what it newly needs), or sampled fresh where the cache
// holds only the base level (which needs the frame's skip grid). Needs the frame's tables and
// block ranges.
inline glm::vec4 cached_pixel(Frame& f, int x, int y) {
    const SampleCache& cache = f.caches.samples;
    if (!cache.has_pixel(x, y)) return fresh_pixel(f, x, y);
    const std::size_t r = cache.ray_index(x, y);
    if (f.overlay_pass) prefetch_next_overlay_ray(cache, x, r);
    if (cache.geometry(r).n == 0) return f.empty_pixel();
    const Ray ray = f.setup->camera.pixel_ray(x, y);
    return with_sample_type(cache, [&](const auto* type) { return composite_cached(f, type, ray, r); });
}

}  // namespace vs
