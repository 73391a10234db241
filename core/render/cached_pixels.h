// Pixels composited from the lazy sample cache: one walk for fills, re-composites and overlays alike.
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/cache/sample_cache.h"
#include "core/march/chunk_lanes.h"
#include "core/march/chunk_range.h"
#include "core/march/ray_march.h"
#include "core/march/ray_sampler.h"
#include "core/render/frame.h"
#include "core/render/fresh_pixels.h"

namespace vs {

// f(null pointer of the cache's sample type): picks the walk for the cache's value width.
template <class F>
decltype(auto) with_sample_type(const SampleCache& cache, F&& f) {
    return cache.value_bits == 8 ? f(static_cast<const CachedSample8*>(nullptr))
                                 : f(static_cast<const CachedSample16*>(nullptr));
}

// A chunk whose whole value range classifies transparent adds nothing, whatever the matte
// (gamma multiplies a zero opacity); for a chunk not sampled the range is the conservative one.
// Pre-integrated, its first segment starts at the value before it, which lies in
// [front_lo, front_hi], so the range tested includes that.
inline bool transparent(const Frame& f, const ChunkEntry& chunk, float front_lo, float front_hi) {
    const SampleCache& cache = f.caches.samples;
    float lo = cache.decode(chunk.min), hi = cache.decode(chunk.max);
    if (f.tables->preintegrated) lo = std::min(lo, front_lo), hi = std::max(hi, front_hi);
    return f.tables->transparent_between(f.setup->table, lo, hi);
}

// The B = 0 composite of the sampled plain chunk `e` of n samples: the stored one, or built
// from its samples through the interior table (the identity where `clear()` says it is transparent,
// which applies exactly as a no-op: c + 0 t, t x 1). With `reuse` a stored one is used, and
// with `keep` a built one is stored, so that later walks neither read its samples nor test its
// range again. `front(shade)` gives the value
// and shade before the chunk (pre-integrated), asked only when the samples are read. Counts the samples it
// reads into `visited`.
template <class Sample, class Clear, class Front>
ChunkComposite plain_chunk(Frame& f, const ChunkEntry& e, int n, bool reuse, bool keep, const Clear& clear,
                           const Front& front, ChunkLanes& lanes, std::uint64_t& visited) {
    SampleCache& cache = f.caches.samples;
    if (reuse)
        if (const ChunkComposite* stored = cache.chunk_composite(e)) return *stored;
    ChunkComposite cc{glm::vec3(0.0f), 1.0f};
    if (!clear()) {
        float prev = 0.0f, prev_shade = 0.0f;
        if (f.tables->preintegrated) prev = front(prev_shade);
        plain_lanes(cache, cache.chunk_samples<Sample>(e), n, *f.tables, prev, prev_shade, lanes);
        cc = lanes.composite();
        visited += std::uint64_t(n);
    }
    if (keep) cache.set_chunk_composite(e, cc);
    return cc;
}

// The walk of one cached ray, chunk by chunk (see chunk_lanes.h), front to back until the
// composite is opaque. The cache is lazy (core/README.md, Sample cache): a chunk the ray
// reaches for the first time gets its entry with a conservative value range, and a chunk not
// sampled yet is sampled, stored and kept the first time a walk finds its range visible
// (plain, a chunk whose samples then all classify transparent keeps only their range). So
// a fill is this walk on an empty ray, and a re-composite or overlay samples exactly what the
// new maps, matte, seeds or cut newly reach: chunks of a range made visible, and tails behind
// what used to be opaque; the test is the walk itself, so nothing that scales opacity needs
// predicting. Then the old rule: a chunk outside the ray's seed span and away from its cut end
// segments has B = 0 and is applied as a unit from its ChunkComposite, built from the interior
// table the first time and, by overlays, stored for the later ones (only overlays store them,
// so their memory follows the seeds; any walk uses those still valid); other chunks go through the general
// per-sample matte and opacity correction. Every cached path follows this one rule, and a
// chunk's samples do not depend on when they were taken, so an overlay pixel equals the full
// re-composite's exactly. Pre-integrated, a chunk's first segment starts at the last sample of
// the chunk before: known when that chunk is sampled, else its value range stands in for the
// transparency test, and a chunk that is composited after one never sampled has that one
// sampled and stored first (so the value before is always the cached one, whatever the walk).
template <class Sample>
glm::vec3 composite_cached(Frame& f, const Sample*, const Ray& ray, std::size_t r) {
    constexpr std::uint32_t kChunk = SampleCache::kChunk;
    static_assert(int(kChunk) <= RaySampler::kLanes, "a chunk is sampled in one call");
    SampleCache& cache = f.caches.samples;
    const RayGeometry& g = cache.geometry(r);
    const CompositeTables& tables = *f.tables;
    RayState<float> st = begin_ray<float>(*f.setup, ray, g);
    const RaySampler sampler(*f.setup, f.grad, ray, st);
    const float ert = f.composite_ert();
    const int last = int(g.n) - 1;
    const bool reuse = f.scene.render.overlay, keep = reuse && f.overlay_pass;
    cache.prefetch_directory(r);
    std::uint64_t visited = 0, sampled = 0;
    ChunkLanes lanes;
    // The running composite in a local: `st` is handed to general_lanes by reference, so
    // its members would be stored and reloaded around every chunk.
    ChunkComposite acc{st.colour, st.trans};
    // A chunk's samples, sampled and quantised now.
    SampleCache::QuantisedChunk taken;
    auto sample_chunk = [&](const float* qx, const float* qy, const float* qz, const float* d, int n) {
        alignas(64) float value[kChunk], shade[kChunk];
        sampler.sample_at(qx, qy, qz, d, n, value, shade);
        cache.quantise_chunk(value, shade, n, taken);
        sampled += std::uint64_t(n);
    };
    // The value and shade of chunk c's last sample.
    auto last_sample = [&](std::uint32_t c, float& shade) {
        const Sample last_one = cache.chunk_samples<Sample>(cache.entry(r, c))[kChunk - 1];
        shade = float(last_one.shade) * cache.shade_scale();
        return cache.decode(last_one.value);
    };
    // Pre-integrated: the range of the value before the chunk (one value, with its shade, when
    // it is known). Four scalars, not one struct shared with RayPrefix: grouped, they made
    // re-composites 5-8% slower (the quick bench, alternated runs), the lambdas below taking
    // the struct by reference.
    float front_lo = 0.0f, front_hi = 0.0f, front_shade = 0.0f;
    bool front_known = false;
    // The chunks in front of the seed span do not depend on the seeds: with composites kept,
    // the walk starts from the ray's kept prefix where that lies in front of this span (and
    // this walk would have reached it: the transmittance only falls), and keeps its own
    // prefix kPrefixMargin chunks in front of the span, so that a seed moved a little toward
    // the eye still finds it. The prefix is this same walk's composite up to there, so the
    // pixel is the same bits.
    constexpr std::uint32_t kNoSpan = ~std::uint32_t(0), kPrefixMargin = 1;
    const std::uint32_t span_chunk = st.seed_hi > st.seed_lo ? std::uint32_t(st.seed_lo) / kChunk : kNoSpan;
    const std::uint32_t keep_at = span_chunk == kNoSpan || span_chunk <= kPrefixMargin ? 0 : span_chunk - kPrefixMargin;
    std::uint32_t start = 0;
    const bool prefixes = reuse && cache.keeps_ray_prefixes();
    if (prefixes)
        if (const RayPrefix* p = cache.ray_prefix(r); p && p->chunk <= span_chunk && p->acc.trans >= ert) {
            start = p->chunk;
            acc = p->acc;
            front_lo = p->front_lo, front_hi = p->front_hi, front_shade = p->front_shade;
            front_known = p->front_known;
        }
    for (std::uint32_t c = start, c0 = start * kChunk; c0 < g.n && acc.trans >= ert; ++c, c0 += kChunk) {
        if (prefixes && c == keep_at && c > start) {
            RayPrefix p;
            p.acc = acc;
            p.front_lo = front_lo, p.front_hi = front_hi, p.front_shade = front_shade;
            p.front_known = front_known;
            p.chunk = c;
            cache.set_ray_prefix(r, p);
        }
        const std::uint32_t end = std::min<std::uint32_t>(c0 + kChunk, g.n);
        const int n = int(end - c0);
        // Sample positions, found once for a chunk met for the first time.
        alignas(64) float qx[kChunk], qy[kChunk], qz[kChunk], d[kChunk];
        const bool first_visit = c == cache.known(r);
        if (first_visit) {
            float lo, hi;
            sampler.positions(int(c0), n, qx, qy, qz, d);
            chunk_value_range(*f.ranges, qx, qy, qz, n, lo, hi);
            cache.add_unsampled(r, lo, hi);
        } else if (c + 1 < cache.known(r) && cache.entry(r, c + 1).sampled()) {
            cache.prefetch_chunk(cache.entry(r, c + 1));
        }
        // The first chunk's first segment has no front: it classifies as its own value alone.
        if (c == 0 && tables.preintegrated) front_lo = cache.decode(cache.entry(r, 0).min), front_hi = cache.decode(cache.entry(r, 0).max);
        // The value and shade before chunk c (c > 0), sampling the chunk before when it never was.
        auto front = [&](float& shade) {
            if (!front_known) {
                if (!cache.entry(r, c - 1).sampled()) {
                    alignas(64) float px[kChunk], py[kChunk], pz[kChunk], pd[kChunk];
                    sampler.positions(int(c0 - kChunk), int(kChunk), px, py, pz, pd);
                    sample_chunk(px, py, pz, pd, int(kChunk));
                    cache.store_chunk(r, c - 1, taken);
                }
                front_lo = front_hi = last_sample(c - 1, front_shade);
                front_known = true;
            }
            shade = front_shade;
            return front_lo;
        };
        // Ends this chunk's step: what the next chunk's segments start from.
        auto next_front = [&]() {
            if (!tables.preintegrated) return;
            const ChunkEntry& e = cache.entry(r, c);
            front_known = e.sampled() && n == int(kChunk);
            if (front_known) front_lo = front_hi = last_sample(c, front_shade);
            else front_lo = cache.decode(e.min), front_hi = cache.decode(e.max);
        };
        if (!cache.entry(r, c).sampled()) {
            if (transparent(f, cache.entry(r, c), front_lo, front_hi)) {
                next_front();
                continue;
            }
            if (!first_visit) sampler.positions(int(c0), n, qx, qy, qz, d);
            sample_chunk(qx, qy, qz, d, n);
            // The conservative range let through a chunk whose samples all classify
            // transparent (mostly the skip grid's apron at surfaces): plain, it needs only its
            // exact range, and a later walk that finds that visible samples it again. Pre-
            // integrated its samples are kept, as the next chunk's first segment starts at its
            // last one.
            if (!tables.preintegrated &&
                transparent(f, ChunkEntry{ChunkPool::kNone, taken.min, taken.max}, front_lo, front_hi)) {
                cache.keep_range_only(r, c, taken);
                continue;
            }
            cache.store_chunk(r, c, taken);
        }
        const ChunkEntry& e = cache.entry(r, c);
        const bool in_seed_span = st.touches_seeds(int(c0), int(end));
        const bool plain = c0 > 0 && int(end) <= last && !in_seed_span;
        auto clear = [&]() { return transparent(f, e, front_lo, front_hi); };
        // With overlays off, no chunk composite is kept or reused: every pixel is
        // composited from its samples (the same arithmetic, so the same bits).
        if (plain) {
            acc.apply(plain_chunk<Sample>(f, e, n, reuse, keep, clear, front, lanes, visited));
        } else if (!clear()) {
            float prev = 0.0f, prev_shade = 0.0f;
            if (tables.preintegrated && c0 > 0) prev = front(prev_shade);
            general_lanes(*f.setup, st, cache, cache.chunk_samples<Sample>(e), int(c0), n, tables, last, in_seed_span,
                          prev, prev_shade, lanes);
            acc.apply(lanes.composite());
            visited += std::uint64_t(n);
        }
        next_front();
    }
    st.colour = acc.colour;
    st.trans = acc.trans;
    f.counters.add(sampled > 0 ? 1 : 0, sampled, visited);
    return finish_ray(*f.setup, st);
}

// A pixel from the cache (sampling what it newly needs), or sampled fresh where the cache
// holds only the base level (which needs the frame's skip grid). Needs the frame's tables and
// block ranges.
inline glm::vec3 cached_pixel(Frame& f, int x, int y) {
    const SampleCache& cache = f.caches.samples;
    if (!cache.has_pixel(x, y)) return fresh_pixel(f, x, y);
    const std::size_t r = cache.ray_index(x, y);
    if (cache.geometry(r).n == 0) return f.background;
    const Ray ray = f.setup->camera.pixel_ray(x, y);
    return with_sample_type(cache, [&](const auto* type) { return composite_cached(f, type, ray, r); });
}

}  // namespace vs
