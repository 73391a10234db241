// Pixels composited from the lazy sample cache: one walk for fills, re-composites and overlays alike.
#pragma once

#include <cstddef>

#include "core/cache/sample_cache.h"
#include "core/render/cached_walk.h"
#include "core/render/frame.h"
#include "core/render/fresh_pixels.h"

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

// A pixel from the cache (sampling what it newly needs), or sampled fresh where the cache
// holds only the base level (which needs the frame's skip grid). Needs the frame's tables and
// block ranges.
inline glm::vec4 cached_pixel(Frame& f, int x, int y) {
    const SampleCache& cache = f.caches.samples;
    if (!cache.has_pixel(x, y)) return fresh_pixel(f, x, y);
    const std::size_t r = cache.ray_index(x, y);
    if (cache.geometry(r).n == 0) return f.empty_pixel();
    const Ray ray = f.setup->camera.pixel_ray(x, y);
    return with_sample_type(cache, [&](const auto* type) { return composite_cached(f, type, ray, r); });
}

}  // namespace vs
