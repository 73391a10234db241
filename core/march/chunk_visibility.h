// Which of a ray's cached chunks the current maps may show, tested eight directory entries at a time.
#pragma once

#include <algorithm>
#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

#include "core/cache/sample_cache.h"
#include "core/maps/transfer_function.h"

namespace vs {

// A window of up to kChunks consecutive chunks of one ray that have directory entries, with a
// bit set for each chunk a walk must step into: its entry's range is not transparent under the
// table (ClassificationTable::transparent_between on the decoded range, as the walk's own test),
// or it reaches where a seed's own maps apply (whose wider test the walk then makes). A chunk
// whose bit is clear adds nothing to the composite, sampled or not, so a walk may pass over it.
// A re-composite walks about ten chunks a ray, two in three of them transparent under the new
// maps; tested one by one, each of those cost a decode, a table test and a branch that
// mispredicted wherever visible and transparent chunks alternate.
struct ChunkVisibility {
    static constexpr std::uint32_t kChunks = 64;
    std::uint32_t first = 0, end = 0;  // the chunks [first, end) covered
    std::uint64_t bits = 0;            // bit c - first: chunk c may be visible

    bool covers(std::uint32_t c) const { return c >= first && c < end; }
    // The first chunk at or after c (c in the window) that may be visible; `end` when none is.
    std::uint32_t next(std::uint32_t c) const {
        const std::uint64_t rest = bits >> (c - first);
        return rest ? c + std::uint32_t(__builtin_ctzll(rest)) : end;
    }

#if defined(__AVX2__) && defined(__FMA__)
    // The window of chunks [c, min(c + count, known)) of ray r; chunks [maps_first, maps_end)
    // reach a seed's own maps. `count` is a multiple of eight, at most kChunks.
    static ChunkVisibility of(const SampleCache& cache, std::size_t r, std::uint32_t c, std::uint32_t count,
                              const ClassificationTable& table, std::uint32_t maps_first, std::uint32_t maps_end) {
        ChunkVisibility w;
        w.first = c;
        w.end = std::min(c + count, cache.known(r));
        const __m256 step = _mm256_set1_ps(cache.decode_step()), base = _mm256_set1_ps(cache.decode_min());
        // An entry is (slot, min, max) in 64 bits: its upper 32-bit half holds min | max << 16.
        const __m256i upper_halves = _mm256_setr_epi32(1, 3, 5, 7, 1, 3, 5, 7);
        const __m256i low16 = _mm256_set1_epi32(0xFFFF);
        for (std::uint32_t g = c; g < w.end; g += 8) {
            const std::uint32_t n = std::min<std::uint32_t>(8, w.end - g);
            alignas(32) ChunkEntry tail[8];
            const ChunkEntry* e = &cache.entry(r, g);
            if (n < 8) {
                std::fill(std::copy(e, e + n, tail), tail + 8, ChunkEntry{ChunkPool::kNone, 0, 0});
                e = tail;
            }
            const __m256i e0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(e));
            const __m256i e1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(e + 4));
            const __m256i ranges = _mm256_blend_epi32(_mm256_permutevar8x32_epi32(e0, upper_halves),
                                                      _mm256_permutevar8x32_epi32(e1, upper_halves), 0xF0);
            // SampleCache::decode: one FMA each.
            const __m256 lo = _mm256_fmadd_ps(_mm256_cvtepi32_ps(_mm256_and_si256(ranges, low16)), step, base);
            const __m256 hi = _mm256_fmadd_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(ranges, 16)), step, base);
            const std::uint32_t visible = ~std::uint32_t(table.transparent_between_eight(lo, hi)) & ((1u << n) - 1);
            w.bits |= std::uint64_t(visible) << (g - c);
        }
        // The chunks that reach a seed's own maps are the walk's to test.
        const std::uint32_t m0 = std::max(maps_first, w.first), m1 = std::min(maps_end, w.end);
        if (m0 < m1) {
            const std::uint32_t span = m1 - m0;
            const std::uint64_t ones = span >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << span) - 1;
            w.bits |= ones << (m0 - w.first);
        }
        return w;
    }
#endif
};

}  // namespace vs
