// Idle-time completion of the lazy sample cache: every chunk of every cached ray sampled and stored.
#include "cache_completion.h"

#include <atomic>

#include "core/march/chunk_range.h"
#include "core/march/ray_sampler.h"
#include "core/render/frame.h"
#include "core/render/path_choice.h"
#include "core/render/render_caches.h"
#include "core/util/parallel_for.h"

namespace vs {
namespace {

// Enters and samples every chunk of cached ray r not sampled yet; returns the samples taken.
std::uint64_t complete_ray(const Frame& f, SampleCache& cache, std::size_t r, const Ray& ray) {
    const RayGeometry& g = cache.geometry(r);
    if (g.n == 0) return 0;
    constexpr std::uint32_t kChunk = SampleCache::kChunk;
    const RenderSetup& s = *f.setup;
    const RayState<float> st = begin_ray<float>(s, ray, g);
    const RaySampler sampler(s, f.grad, ray, st);
    alignas(64) float qx[kChunk], qy[kChunk], qz[kChunk], d[kChunk], value[kChunk];
    alignas(64) std::uint16_t code[kChunk];
    SampleCache::QuantisedChunk taken;
    std::uint64_t samples = 0;
    const std::uint32_t chunks = (g.n + kChunk - 1) / kChunk;
    for (std::uint32_t c = 0; c < chunks; ++c) {
        const std::uint32_t c0 = c * kChunk;
        const int n = int(std::min(kChunk, g.n - c0));
        const bool entered = c < cache.known(r);
        if (entered && cache.entry(r, c).sampled()) continue;
        sampler.positions(int(c0), n, qx, qy, qz, d);
        if (!entered) {
            // The entry the walk would give it, published before its samples (as the walk does).
            float lo, hi;
            chunk_value_range(*f.ranges, qx, qy, qz, n, lo, hi);
            cache.add_unsampled(r, lo, hi);
        }
        // Values and normal codes, as the walks store them (core/README.md, Shading).
        sampler.sample_codes(qx, qy, qz, n, value, code);
        cache.quantise_chunk(value, code, n, taken);
        if (cache.labelled()) sampler.label_codes_at(qx, qy, qz, n, taken.labels);
        cache.store_chunk(r, c, taken);
        samples += std::uint64_t(n);
    }
    return samples;
}

}  // namespace

CompletionStats complete_sample_cache(const Scene& scene, const VolumePtr& volume, RenderCaches& caches,
                                      const CancelToken& cancel, const RenderPolicy& policy) {
    CompletionStats stats;
    RenderCachesImpl& impl = caches.impl();
    SampleCache& cache = impl.samples;
    if (!volume || !cache.complete || !scene.render.cache || scene.render.reference) return stats;
    if (!(cache.key == frame_keys(scene, *volume, policy.labels.get()).samples)) return stats;
    const LevelCallback no_levels;
    Frame f(scene, volume, impl, cancel, no_levels, policy);
    f.prepare_cached_walks();
    const int stride = cache.stride;
    const int columns = (cache.width + stride - 1) / stride, rows = (cache.height + stride - 1) / stride;
    std::atomic<std::uint64_t> samples{0};
    std::atomic<bool> stopped{false};
    parallel_for(0, rows, [&](int row) {
        if (cancel.cancelled()) {
            stopped = true;
            return;
        }
        std::uint64_t taken = 0;
        for (int column = 0; column < columns; ++column) {
            const int x = column * stride, y = row * stride;
            taken += complete_ray(f, cache, cache.ray_index(x, y), f.setup->camera.pixel_ray(x, y));
        }
        samples += taken;
    });
    stats.samples = samples;
    stats.completed = !stopped && !cancel.cancelled();
    stats.ms = ms_since(f.start);
    return stats;
}

}  // namespace vs
