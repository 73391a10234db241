// Table reads for a chunk's samples: classification rows and pre-integrated pairs, interpolated into four arrays.
#pragma once

#include <algorithm>
#include <cstdint>

#include <glm/vec4.hpp>

#include "core/cache/sample_cache.h"
#include "core/march/composite_tables.h"
#include "core/util/sse_lanes.h"

namespace vs {

// The kernels below are written for GCC's vectoriser, which is particular: every table and
// array is a __restrict parameter (restrict on a local pointer is not enough), clamps are
// written out as selects (a helper function or std::clamp, which returns a reference, makes it
// give up), and tables are indexed from their base pointer with plain ints.
namespace lanes {

#if defined(__SSE2__)
// a + (b - a) t as one FMA where there is one (as a multiply and an add, the table reads'
// lerps are a third of their arithmetic).
[[gnu::always_inline]] inline __m128 lerp(__m128 a, __m128 b, __m128 t) {
#if defined(__FMA__)
    return _mm_fmadd_ps(_mm_sub_ps(b, a), t, a);
#else
    return sse::lerp(a, b, t);
#endif
}
#endif
#if defined(__AVX2__)
// The same on eight lanes (two table rows at once).
[[gnu::always_inline]] inline __m256 lerp(__m256 a, __m256 b, __m256 t) {
#if defined(__FMA__)
    return _mm256_fmadd_ps(_mm256_sub_ps(b, a), t, a);
#else
    return _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), t));
#endif
}
#endif

#if defined(__AVX2__)
// The lerped rows of eight samples as four columns (r, g, b, a): row[k] is sample k's row i
// (times 4) and f the eight fractions. A sample's rows i and i + 1 are one 32-byte load; the
// eight loads are transposed so that each channel's rows i sit in one half of a register and
// its rows i + 1 in the other, and the lerps run on the columns.
[[gnu::always_inline]] inline void lerp_eight_rows(const float* __restrict rows, const int* row, __m256 f, __m256& r,
                                                   __m256& g, __m256& b, __m256& a) {
    // In each 128-bit half, the 4x4 transpose of four samples' rows.
    auto transpose4 = [](__m256& x0, __m256& x1, __m256& x2, __m256& x3) {
        const __m256 t0 = _mm256_unpacklo_ps(x0, x1), t1 = _mm256_unpackhi_ps(x0, x1);
        const __m256 t2 = _mm256_unpacklo_ps(x2, x3), t3 = _mm256_unpackhi_ps(x2, x3);
        auto low = [](__m256 u, __m256 v) {
            return _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(u), _mm256_castps_pd(v)));
        };
        auto high = [](__m256 u, __m256 v) {
            return _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(u), _mm256_castps_pd(v)));
        };
        x0 = low(t0, t2), x1 = high(t0, t2), x2 = low(t1, t3), x3 = high(t1, t3);
    };
    auto pair = [&](int k) { return _mm256_loadu_ps(rows + row[k]); };
    // After the transposes, channel c of samples 0..3 is x_c: (rows i | rows i + 1), and of
    // samples 4..7 y_c.
    __m256 x0 = pair(0), x1 = pair(1), x2 = pair(2), x3 = pair(3);
    __m256 y0 = pair(4), y1 = pair(5), y2 = pair(6), y3 = pair(7);
    transpose4(x0, x1, x2, x3);
    transpose4(y0, y1, y2, y3);
    auto column = [&](__m256 x, __m256 y) {
        return lerp(_mm256_permute2f128_ps(x, y, 0x20), _mm256_permute2f128_ps(x, y, 0x31), f);
    };
    r = column(x0, y0);
    g = column(x1, y1);
    b = column(x2, y2);
    a = column(x3, y3);
}

// table_rows' lerps for the whole groups of eight of n samples, row[k] being sample k's row i
// (times 4) and frac[k] its fraction; returns how many samples it did.
[[gnu::always_inline]] inline int lerp_rows_by_columns(const float* __restrict rows, const int* row,
                                                       const float* frac, int n, float* __restrict r,
                                                       float* __restrict g, float* __restrict b,
                                                       float* __restrict a) {
    int j = 0;
    for (; j + 8 <= n; j += 8) {
        __m256 cr, cg, cb, ca;
        lerp_eight_rows(rows, row + j, _mm256_load_ps(frac + j), cr, cg, cb, ca);
        _mm256_storeu_ps(r + j, cr);
        _mm256_storeu_ps(g + j, cg);
        _mm256_storeu_ps(b + j, cb);
        _mm256_storeu_ps(a + j, ca);
    }
    return j;
}
#endif

#if defined(__AVX2__)
// table_rows' row indices (times 4, into the eight ints at `row`) and fractions (returned) of
// eight values, with the same arithmetic as its index loop below, on one register.
[[gnu::always_inline]] inline __m256 eight_table_coordinates(__m256 value, float lo, float scale, int* row) {
    constexpr int size = ClassificationTable::kSize;
    __m256 x = _mm256_mul_ps(_mm256_sub_ps(value, _mm256_set1_ps(lo)), _mm256_set1_ps(scale));
    x = _mm256_max_ps(x, _mm256_setzero_ps());  // NaN-safe: for a NaN maxps gives its second operand, 0
    x = _mm256_min_ps(x, _mm256_set1_ps(float(size - 1)));
    const __m256i i = _mm256_min_epi32(_mm256_cvttps_epi32(x), _mm256_set1_epi32(size - 2));
    _mm256_store_si256(reinterpret_cast<__m256i*>(row), _mm256_slli_epi32(i, 2));
    return _mm256_sub_ps(x, _mm256_cvtepi32_ps(i));
}
#endif

// Rows of an (r, g, b, a) table of ClassificationTable::kSize entries, linearly interpolated
// at n values (index (value - lo) * scale, clamped), into four arrays.
//
// Written by hand because what GCC makes of the plain loop is sixteen 4-lane gathers per 8
// samples with 64-bit indices and spills, which profiled as over half of a re-composite (and
// AVX2 gathers of the columns are slower still on the machines measured). With AVX2, a
// sample's rows i and i + 1 are one 32-byte load, eight samples' loads are transposed into
// columns (rows i in one half of each register, rows i + 1 in the other), and the lerps run
// on the columns, eight samples per FMA with the fractions loaded as a vector: the same
// arithmetic per element as the lerp of rows, so the same bits, in 0.83 of the time timed
// alone (docs/performance.md, A re-composite). With SSE alone (the x86-64 baseline) each sample is two 16-byte row
// loads and a lerp, and four samples are transposed into the four arrays. Other targets take
// the plain loop.
inline void table_rows(const float* __restrict value, const float* __restrict rows, float lo, float scale,
                       float* __restrict r, float* __restrict g, float* __restrict b, float* __restrict a, int n) {
    constexpr int size = ClassificationTable::kSize;
    const float top = float(size - 1);
    // Row index and fraction; the index stops one short of the top so that row i + 1 always
    // exists (at the top, f = 1 selects the last row).
    alignas(64) int row[SampleCache::kChunk];
    alignas(64) float frac[SampleCache::kChunk];
    for (int j = 0; j < n; ++j) {
        float x = (value[j] - lo) * scale;
        x = x > 0.0f ? x : 0.0f;  // NaN-safe: NaN becomes 0
        x = x > top ? top : x;
        int i = int(x);
        i = i < size - 2 ? i : size - 2;
        row[j] = 4 * i;
        frac[j] = x - float(i);
    }
    int j = 0;
#if defined(__AVX2__)
    j = lerp_rows_by_columns(rows, row, frac, n, r, g, b, a);
#endif
#if defined(__SSE2__)
    auto lerp_row = [&](int k) {
        return lerp(_mm_loadu_ps(rows + row[k]), _mm_loadu_ps(rows + row[k] + 4), _mm_set1_ps(frac[k]));
    };
    j = sse::store_rows_as_columns(lerp_row, n, r, g, b, a, j);
#endif
    for (; j < n; ++j) {
        const float* p = rows + row[j];
        const float f = frac[j];
        r[j] = p[0] + (p[4] - p[0]) * f;
        g[j] = p[1] + (p[5] - p[1]) * f;
        b[j] = p[2] + (p[6] - p[2]) * f;
        a[j] = p[3] + (p[7] - p[3]) * f;
    }
}

// Adds a PairTable's residual to the n segments' bilinear reads (r, g, b, a), clamped at 0:
// its weighted mean over each segment's values (PairTable), from the residual's integral at
// the two ends, or from the residual at the middle for ends less than one classification entry
// apart, where the integral's difference would cancel. `y` holds the n + 1 ends' continuous
// classification-table indices. Only chunks whose values see a nonzero residual come here,
// and only their segments that see one do the reads.
inline void add_residual(const PairTable& pair_table, float fine_per_node, const float* __restrict y,
                         float* __restrict r, float* __restrict g, float* __restrict b, float* __restrict a,
                         int n) {
    const float nodes_per_entry = 1.0f / fine_per_node;
    // Most segments of such a chunk see none of the residual's nonzero entries either: the
    // test for all of them first, in one loop that vectorises (tested one by one, in the
    // loop below, it measured a third of the pre-integrated re-composite's table reads on the
    // head phantom).
    alignas(64) int sees[SampleCache::kChunk];
    const std::int32_t* __restrict before = pair_table.nonzero_before.data();
    for (int j = 0; j < n; ++j) {
        const float y_lo = y[j] < y[j + 1] ? y[j] : y[j + 1], y_hi = y[j] < y[j + 1] ? y[j + 1] : y[j];
        sees[j] = PairTable::residual_between(before, y_lo, y_hi) ? 1 : 0;
    }
    for (int j = 0; j < n; ++j) {
        if (!sees[j]) continue;
        const ResidualFactors use = ResidualFactors::of(y[j], y[j + 1], nodes_per_entry);
        glm::vec4 mean(0.0f);
        if (use.span_factor != 0.0f) {
            mean = (PairTable::read(pair_table.residual_integral, y[j + 1]) -
                    PairTable::read(pair_table.residual_integral, y[j])) *
                   use.span_factor;
        } else {
            mean = PairTable::read(pair_table.residual, 0.5f * (y[j] + y[j + 1])) * use.mid_weight;
        }
        r[j] = std::max(r[j] + mean.x, 0.0f);
        g[j] = std::max(g[j] + mean.y, 0.0f);
        b[j] = std::max(b[j] + mean.z, 0.0f);
        a[j] = std::max(a[j] + mean.w, 0.0f);
    }
}

// A PreintegrationTable's PairTable at the n segments (value[j - 1], value[j]) (`prev`
// standing for value[-1]), bilinearly interpolated, into four arrays, plus the residual where
// the segments' values see one (add_residual): as table_rows, with four row loads a pair (two
// adjacent in each of two rows of the table). A segment's front is the segment before's back,
// so each value's node and fraction are found once.
inline void pair_rows(float prev, const float* __restrict value, const PreintegrationTable& table,
                      const PairTable& pair_table, float* __restrict r, float* __restrict g, float* __restrict b,
                      float* __restrict a, int n) {
    constexpr int kEnds = SampleCache::kChunk + 1;
    if (n <= 0) __builtin_unreachable();  // a chunk has samples (tells the compiler `node` is written)
    const int size = table.size;
    const float lo = table.min, scale = table.scale;
    const float* __restrict rows = &pair_table.pairs[0].x;
    const float top = float(size - 1);
    const int stride = 4 * size;
    // The segments' ends, prev first, and the node and fraction of each.
    alignas(64) float ends[kEnds], frac[kEnds];
    alignas(64) int node[kEnds];
    ends[0] = prev;
    for (int j = 0; j < n; ++j) ends[j + 1] = value[j];
    for (int j = 0; j <= n; ++j) {
        float x = (ends[j] - lo) * scale;
        x = x > 0.0f ? x : 0.0f;  // NaN-safe: NaN becomes 0
        x = x > top ? top : x;
        int i = int(x);
        i = i < size - 2 ? i : size - 2;
        node[j] = i;
        frac[j] = x - float(i);
    }
    alignas(64) int base[SampleCache::kChunk];
    for (int j = 0; j < n; ++j) base[j] = node[j] * stride + 4 * node[j + 1];
    const float* ffront = frac;
    const float* fback = frac + 1;
    int j = 0;
    // The front lerp first, at the back node and the one after, then the back lerp between
    // the two (PairTable::bilinear's order, which the residual is taken against).
#if defined(__AVX2__)
    // A row and its neighbour are adjacent: one 32-byte load for both, so two loads a pair
    // instead of four 16-byte ones, and the front lerp on both at once (this function is the
    // largest part of a pre-integrated re-composite's time).
    auto lerp_pair = [&](int q) {
        const float* p = rows + base[q];
        const __m256 at_back = lerp(_mm256_loadu_ps(p), _mm256_loadu_ps(p + stride), _mm256_set1_ps(ffront[q]));
        return lerp(_mm256_castps256_ps128(at_back), _mm256_extractf128_ps(at_back, 1), _mm_set1_ps(fback[q]));
    };
    j = sse::store_rows_as_columns(lerp_pair, n, r, g, b, a);
#elif defined(__SSE2__)
    auto lerp_pair = [&](int q) {
        const float* p = rows + base[q];
        const __m128 ff = _mm_set1_ps(ffront[q]);
        const __m128 at_back = lerp(_mm_loadu_ps(p), _mm_loadu_ps(p + stride), ff);
        const __m128 after = lerp(_mm_loadu_ps(p + 4), _mm_loadu_ps(p + stride + 4), ff);
        return lerp(at_back, after, _mm_set1_ps(fback[q]));
    };
    j = sse::store_rows_as_columns(lerp_pair, n, r, g, b, a);
#endif
    for (; j < n; ++j) {
        const float* p = rows + base[j];
        const float* q = p + stride;
        const float fb = fback[j], ff = ffront[j];
        float out[4];
        for (int c = 0; c < 4; ++c) {
            const float at_back = p[c] + (q[c] - p[c]) * ff, after = p[c + 4] + (q[c + 4] - p[c + 4]) * ff;
            out[c] = at_back + (after - at_back) * fb;
        }
        r[j] = out[0];
        g[j] = out[1];
        b[j] = out[2];
        a[j] = out[3];
    }
    // Most maps are linear within a node nearly everywhere, where the residual is zero. (Over
    // the nodes, whose integer reduction vectorises where the floats' does not.)
    int node_lo = node[0], node_hi = node[0];
    for (int q = 1; q <= n; ++q) {
        node_lo = node[q] < node_lo ? node[q] : node_lo;
        node_hi = node[q] > node_hi ? node[q] : node_hi;
    }
    const float fine_per_node = table.fine_per_node;
    if (!pair_table.residual_between(float(node_lo) * fine_per_node, float(node_hi + 1) * fine_per_node)) return;
    alignas(64) float y[kEnds];
    for (int q = 0; q <= n; ++q) y[q] = (float(node[q]) + frac[q]) * fine_per_node;  // node + frac is x exactly
    add_residual(pair_table, fine_per_node, y, r, g, b, a, n);
}

}  // namespace lanes

}  // namespace vs
