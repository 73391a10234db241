// A chunk's conservative value range before it is sampled: what lets the lazy cache skip it exactly.
#pragma once

#include <cstdint>
#include <limits>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "core/march/ray_sampler.h"
#include "core/march/skip_grid.h"

namespace vs {

// The range [lo, hi] of every value n samples at voxel-space positions (qx, qy, qz) from
// RaySampler::positions can take: the union of the value ranges of the blocks they fall in (each with the one-voxel apron that
// trilinear samples reach). The block of a sample is then the block its cells are read from;
// a position a rounding error away from a block face reads the neighbouring voxel with a
// weight of that error, which moves the value by far less than the one-entry margin
// ClassificationTable::transparent_between adds. The position arrays hold RaySampler::kLanes
// floats; those past n are read but never used.
inline void chunk_value_range(const BlockRanges& ranges, const float* qx, const float* qy, const float* qz, int n,
                              float& lo, float& hi) {
    constexpr int kLanes = RaySampler::kLanes;
#if defined(__AVX2__)
    // Eight samples at a time: their blocks, then two gathers and a vector min and max, by
    // hand: GCC leaves the loops below scalar (a compare and a select per sample), and in a
    // fill those took about as long as the sampling they decide on.
    static_assert(kLanes % 8 == 0, "whole vectors");
    const glm::ivec3 nb = ranges.blocks();
    const __m256 scale = _mm256_set1_ps(1.0f / BlockRanges::kBlock);
    const __m256i zero = _mm256_setzero_si256(), lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    auto axis = [&](const float* q, int j, int blocks) {
        const __m256i b = _mm256_cvttps_epi32(_mm256_mul_ps(_mm256_loadu_ps(q + j), scale));
        return _mm256_min_epi32(_mm256_max_epi32(b, zero), _mm256_set1_epi32(blocks - 1));
    };
    __m256 vlo = _mm256_set1_ps(std::numeric_limits<float>::infinity());
    __m256 vhi = _mm256_set1_ps(-std::numeric_limits<float>::infinity());
    __m256i first = zero;
    for (int j = 0; j < n; j += 8) {
        const __m256i z = axis(qz, j, nb.z), y = axis(qy, j, nb.y), x = axis(qx, j, nb.x);
        __m256i block = _mm256_add_epi32(
            _mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(z, _mm256_set1_epi32(nb.y)), y),
                               _mm256_set1_epi32(nb.x)),
            x);
        if (j == 0) first = _mm256_permutevar8x32_epi32(block, zero);
        // Lanes past n repeat the first sample's block.
        if (n - j < 8) block = _mm256_blendv_epi8(first, block, _mm256_cmpgt_epi32(_mm256_set1_epi32(n - j), lane));
        // Four blocks' (lo, hi) per gather, as 64-bit lanes: (lo0 hi0 lo1 hi1 ...).
        const auto* spans = reinterpret_cast<const long long*>(ranges.spans());
        for (int half = 0; half < 2; ++half) {
            const __m128i four = half ? _mm256_extracti128_si256(block, 1) : _mm256_castsi256_si128(block);
            const __m256 pairs = _mm256_castsi256_ps(_mm256_i32gather_epi64(spans, four, 8));
            vlo = _mm256_min_ps(vlo, pairs);
            vhi = _mm256_max_ps(vhi, pairs);
        }
    }
    // The even lanes of vlo are minima of lo, the odd lanes of vhi maxima of hi.
    alignas(32) float l[8], h[8];
    _mm256_store_ps(l, vlo);
    _mm256_store_ps(h, vhi);
    float a = l[0], b = h[1];
    for (int k = 2; k < 8; k += 2) a = l[k] < a ? l[k] : a, b = h[k + 1] > b ? h[k + 1] : b;
    lo = a;
    hi = b;
#else
    constexpr int kRuns = 8;  // independent min/max runs
    static_assert(kLanes % kRuns == 0, "whole runs");
    alignas(64) int block[kLanes];
    for (int j = 0; j < n; ++j) block[j] = ranges.index_of(qx[j], qy[j], qz[j]);
    // A short chunk repeats its first block, so every run reads kLanes / kRuns blocks.
    for (int j = n; j < kLanes; ++j) block[j] = block[0];
    const BlockRanges::Span* spans = ranges.spans();
    // Every sample's block, repeats included, over a fixed count in kRuns independent runs:
    // a single min/max chain (a compare and a select per sample, each waiting for the last)
    // took a fifth of a fill's time, and skipping repeats with a branch mispredicts at every
    // block face.
    alignas(32) float a[kRuns], b[kRuns];
    for (int k = 0; k < kRuns; ++k) a[k] = std::numeric_limits<float>::infinity(), b[k] = -a[k];
    for (int q = 0; q < kLanes; q += kRuns)
        for (int k = 0; k < kRuns; ++k) {
            const float mn = spans[block[q + k]].lo, mx = spans[block[q + k]].hi;
            a[k] = mn < a[k] ? mn : a[k];
            b[k] = mx > b[k] ? mx : b[k];
        }
    for (int k = 1; k < kRuns; ++k) {
        a[0] = a[k] < a[0] ? a[k] : a[0];
        b[0] = b[k] > b[0] ? b[k] : b[0];
    }
    lo = a[0];
    hi = b[0];
#endif
}

}  // namespace vs
