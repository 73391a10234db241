// Sampling one ray into the sample cache, chunk by chunk: the inner loop of a cache fill.
#pragma once

#include <algorithm>

#include "core/march/ray_sampler.h"
#include "core/cache/sample_cache.h"

namespace vs {

// Samples every sample of the ray (no early termination and no skipping, so that a later
// opacity edit can reveal anything) and stores value and shade at `offset`, a chunk of
// SampleCache::kChunk samples at a time: the RaySampler's vectorised fetch and shading, then
// SampleCache::store_chunk's quantisation and the chunk's value range, written once.
inline void fill_ray(const RenderSetup& s, const GradientVolume& grad, const Ray& ray, const RayGeometry& g,
                     SampleCache& cache, std::uint64_t offset) {
    constexpr std::uint32_t kChunk = SampleCache::kChunk;
    static_assert(int(kChunk) <= RaySampler::kLanes, "a chunk is sampled in one call");
    const RayState<float> st = begin_ray<float>(s, ray, g);
    const RaySampler sampler(s, grad, ray, st);
    for (std::uint32_t c0 = 0; c0 < g.n; c0 += kChunk) {
        const int n = int(std::min(kChunk, g.n - c0));
        alignas(64) float value[kChunk], shade[kChunk];
        sampler.sample(int(c0), n, value, shade);
        cache.store_chunk(offset + c0, value, shade, n);
    }
}

}  // namespace vs
