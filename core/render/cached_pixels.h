// Pixels composited from the sample cache: one walk for re-composites, overlays and fills alike.
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/cache/sample_cache.h"
#include "core/march/chunk_lanes.h"
#include "core/march/ray_march.h"
#include "core/render/frame.h"
#include "core/render/fresh_pixels.h"

namespace vs {

// f(samples) with the cache's sample array of its value width.
template <class F>
decltype(auto) with_samples(const SampleCache& cache, F&& f) {
    return cache.value_bits == 8 ? f(cache.samples8()) : f(cache.samples16());
}

// A chunk whose whole value range classifies transparent adds nothing, whatever the matte
// (gamma multiplies a zero opacity).
inline bool transparent(const Frame& f, const ChunkRecord& chunk) {
    const SampleCache& cache = f.caches.samples;
    return f.setup->table.transparent_between(cache.decode(chunk.min), cache.decode(chunk.max));
}

// The B = 0 composite of the plain chunk of n samples at `at`: the stored one, or built
// from its samples through the interior table (the identity where its range is
// transparent, which applies exactly as a no-op: c + 0 t, t x 1) and stored when `keep`,
// so that later walks neither read its samples nor test its range again. Counts the
// samples it reads into `visited`.
template <class Sample>
ChunkComposite plain_chunk(Frame& f, const Sample* samples, std::uint64_t at, int n, bool keep, ChunkLanes& lanes,
                           std::uint64_t& visited) {
    SampleCache& cache = f.caches.samples;
    const ChunkRecord& chunk = cache.chunk(at);
    if (keep)
        if (const ChunkComposite* stored = cache.chunk_composite(chunk)) return *stored;
    ChunkComposite cc{glm::vec3(0.0f), 1.0f};
    if (!transparent(f, chunk)) {
        plain_lanes(cache, samples, at, n, *f.tables, lanes);
        cc = lanes.composite();
        visited += std::uint64_t(n);
    }
    if (keep) cache.set_chunk_composite(at, cc);
    return cc;
}

// The re-composite inner loop, chunk by chunk (see chunk_lanes.h), with a transparency test
// on each chunk's value range first. A chunk outside the ray's seed span and away from its
// cut end segments has B = 0, so it is applied as a unit from its ChunkComposite, built
// from the interior table the first time and reused by later overlays; other chunks go
// through the general per-sample matte and opacity correction. Every cached path follows
// this one rule, so an overlay pixel equals the full re-composite's exactly.
template <class Sample>
glm::vec3 composite_cached(Frame& f, const Sample* samples, const Ray& ray, const RayGeometry& g,
                           std::uint64_t offset, std::uint64_t sampled) {
    SampleCache& cache = f.caches.samples;
    const CompositeTables& tables = *f.tables;
    RayState<float> st = begin_ray<float>(*f.setup, ray, g);
    const float ert = f.composite_ert();
    const int last = int(g.n) - 1;
    const bool reuse = f.scene.render.overlay;
    // The samples read one by one: the first chunk, and the seed span.
    cache.prefetch(offset, 0, std::min<std::uint32_t>(g.n, SampleCache::kChunk), g.n);
    if (st.seed_hi > st.seed_lo) cache.prefetch(offset, std::uint32_t(st.seed_lo), std::uint32_t(st.seed_hi), 0);
    std::uint64_t visited = 0;
    ChunkLanes lanes;
    // The running composite in a local: `st` is handed to general_lanes by reference, so
    // its members would be stored and reloaded around every chunk.
    ChunkComposite acc{st.colour, st.trans};
    for (std::uint32_t c0 = 0; c0 < g.n && acc.trans >= ert; c0 += SampleCache::kChunk) {
        const std::uint32_t end = std::min<std::uint32_t>(c0 + SampleCache::kChunk, g.n);
        const int n = int(end - c0);
        const bool plain = c0 > 0 && int(end) <= last && (int(end) <= st.seed_lo || int(c0) >= st.seed_hi);
        // With overlays off, no chunk composite is kept or reused: every pixel is
        // composited from its samples (the same arithmetic, so the same bits).
        if (plain) {
            acc.apply(plain_chunk(f, samples, offset + c0, n, reuse, lanes, visited));
            continue;
        }
        if (transparent(f, cache.chunk(offset + c0))) continue;
        general_lanes(*f.setup, st, cache, samples, offset, int(c0), n, tables, last, lanes);
        acc.apply(lanes.composite());
        visited += std::uint64_t(n);
    }
    st.colour = acc.colour;
    st.trans = acc.trans;
    f.counters.add(sampled > 0 ? 1 : 0, sampled, visited);
    return finish_ray(*f.setup, st);
}

// The cached ray at `offset` composited; `sampled`: how many of its samples this frame took fresh.
inline glm::vec3 composite_cached(Frame& f, const Ray& ray, const RayGeometry& g, std::uint64_t offset,
                                  std::uint64_t sampled) {
    return with_samples(f.caches.samples,
                        [&](const auto* samples) { return composite_cached(f, samples, ray, g, offset, sampled); });
}

// A pixel from the cache, or sampled fresh where the cache holds only the base level (which
// needs the frame's skip grid).
inline glm::vec3 cached_pixel(Frame& f, int x, int y) {
    const SampleCache& cache = f.caches.samples;
    if (!cache.has_pixel(x, y)) return fresh_pixel(f, x, y);
    const RayGeometry& g = cache.geometry(x, y);
    if (g.n == 0) return f.background;
    return composite_cached(f, f.setup->camera.pixel_ray(x, y), g, cache.offset(x, y), 0);
}

}  // namespace vs
