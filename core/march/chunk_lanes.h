// Compositing one chunk of cached samples in two passes: independent per-sample work, then the recurrence.
#pragma once

#include <cmath>
#include <type_traits>

#include <glm/vec3.hpp>

#include "core/march/composite_tables.h"
#include "core/march/ray_march.h"
#include "core/march/render_setup.h"
#include "core/cache/sample_cache.h"
#include "core/util/sse_lanes.h"

namespace vs {

// A sample's work (dequantise, classify, matte, opacity correction) does not depend on the
// samples before it; only `colour += trans * c; trans *= 1 - alpha` does. Done sample by sample,
// each sample's chain of table reads (well over 100 cycles) left the core waiting, since only
// a few samples fit in its out-of-order window. Here the first pass runs over the whole chunk
// as plain loops over arrays, which the compiler vectorises (the table reads are written by
// hand, see lanes::table_rows), and the second composites the chunk on its own (composite()),
// which a walk then applies as a unit. Every composite goes through these (cached and fresh),
// so overlays, re-composites and the fill's composite agree to the bit.
struct ChunkLanes {
    static constexpr int kMax = int(SampleCache::kChunk);
    int n = 0;
    alignas(64) float r[kMax], g[kMax], b[kMax];  // colour * alpha * shade
    alignas(64) float keep[kMax];                 // 1 - alpha

    // The chunk composited on its own, in front of transmittance 1. Sample by sample, each
    // sample waits for the one before (an FMA per channel, ~4 cycles); here four runs of a
    // quarter chunk are composited independently, so their chains can overlap, and then
    // combined front to back (re-composites ~5% faster than one chain). A full chunk with
    // AVX2 goes through composite_scan() instead.
    ChunkComposite composite() const {
#if defined(__AVX2__) && defined(__FMA__)
        if (n == kMax) return composite_scan();
#endif
        constexpr int kRuns = 4, kRun = kMax / kRuns;
        static_assert(kMax % kRuns == 0, "runs divide the chunk");
        glm::vec3 colour[kRuns];
        float trans[kRuns];
        for (int q = 0; q < kRuns; ++q) {
            glm::vec3 c(0.0f);
            float t = 1.0f;
            const int end = n < (q + 1) * kRun ? n : (q + 1) * kRun;
            for (int j = q * kRun; j < end; ++j) {
                c.x += r[j] * t;
                c.y += g[j] * t;
                c.z += b[j] * t;
                t *= keep[j];
            }
            colour[q] = c;
            trans[q] = t;
        }
        ChunkComposite cc{colour[0], trans[0]};
        for (int q = 1; q < kRuns; ++q) cc.apply({colour[q], trans[q]});
        return cc;
    }

#if defined(__AVX2__) && defined(__FMA__)
    // The recurrence without a chain through every sample: the transmittance in front of
    // sample j is the product of keep over the samples before it, found for eight samples at
    // once by a log-step scan (three shifted multiplies), times the product over the vectors
    // before; the colour is then a dot product of the terms with those transmittances, eight
    // FMAs wide. Only the carry between the four vectors is serial. The profile had the
    // four-run recurrence at over a third of the walk's own time (core/README.md, Compositing).
    ChunkComposite composite_scan() const {
        static_assert(kMax % 8 == 0, "whole vectors");
        const __m256 ones = _mm256_set1_ps(1.0f);
        const __m256i by1 = _mm256_setr_epi32(0, 0, 1, 2, 3, 4, 5, 6);
        const __m256i by2 = _mm256_setr_epi32(0, 0, 0, 1, 2, 3, 4, 5);
        const __m256i by4 = _mm256_setr_epi32(0, 0, 0, 0, 0, 1, 2, 3);
        const __m256i top = _mm256_set1_epi32(7);
        // x shifted up by k lanes, ones shifted in.
        auto shifted = [&](__m256 x, __m256i by, auto low_lanes) {
            return _mm256_blend_ps(_mm256_permutevar8x32_ps(x, by), ones, decltype(low_lanes)::value);
        };
        using L1 = std::integral_constant<int, 0x01>;
        using L2 = std::integral_constant<int, 0x03>;
        using L4 = std::integral_constant<int, 0x0F>;
        __m256 carry = ones, sr = _mm256_setzero_ps(), sg = sr, sb = sr;
        for (int q = 0; q < kMax; q += 8) {
            __m256 p = _mm256_load_ps(keep + q);  // becomes the inclusive product within the vector
            p = _mm256_mul_ps(p, shifted(p, by1, L1{}));
            p = _mm256_mul_ps(p, shifted(p, by2, L2{}));
            p = _mm256_mul_ps(p, shifted(p, by4, L4{}));
            const __m256 in_front = _mm256_mul_ps(carry, shifted(p, by1, L1{}));
            sr = _mm256_fmadd_ps(_mm256_load_ps(r + q), in_front, sr);
            sg = _mm256_fmadd_ps(_mm256_load_ps(g + q), in_front, sg);
            sb = _mm256_fmadd_ps(_mm256_load_ps(b + q), in_front, sb);
            carry = _mm256_mul_ps(carry, _mm256_permutevar8x32_ps(p, top));
        }
        auto sum = [](__m256 v) {
            __m128 x = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
            x = _mm_add_ps(x, _mm_movehl_ps(x, x));
            x = _mm_add_ss(x, _mm_shuffle_ps(x, x, 1));
            return _mm_cvtss_f32(x);
        };
        return {glm::vec3(sum(sr), sum(sg), sum(sb)), _mm256_cvtss_f32(carry)};
    }
#endif
};

// Dequantised values and shades of the n samples of one cached chunk.
template <class Sample>
inline void unpack_samples(const SampleCache& cache, const Sample* samples, int n, float* value, float* shade) {
    const float shade_scale = cache.shade_scale();
    for (int j = 0; j < n; ++j) {
        const Sample s = samples[j];
        value[j] = cache.decode(s.value);
        shade[j] = float(s.shade) * shade_scale;
    }
}

// The kernels below are written for GCC's vectoriser, which is particular: every table and
// array is a __restrict parameter (restrict on a local pointer is not enough), clamps are
// written out as selects (a helper function or std::clamp, which returns a reference, makes it
// give up), and tables are indexed from their base pointer with plain ints.
namespace lanes {

#if defined(__SSE2__)
// a + (b - a) t as one FMA where there is one (the table reads' lerps were a third of their
// arithmetic as a multiply and an add).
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

// Rows of an (r, g, b, a) table of ClassificationTable::kSize entries, linearly interpolated
// at n values (index (value - lo) * scale, clamped), into four arrays.
//
// Written by hand with SSE (the x86-64 baseline) because what GCC makes of the plain loop is
// sixteen 4-lane gathers per 8 samples with 64-bit indices and spills, which profiled as over
// half of a re-composite: here each sample is two 16-byte row loads and a lerp, and four
// samples are transposed into the four arrays. Other targets take the plain loop.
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
#if defined(__SSE2__)
    auto lerp_row = [&](int k) {
        return lerp(_mm_loadu_ps(rows + row[k]), _mm_loadu_ps(rows + row[k] + 4), _mm_set1_ps(frac[k]));
    };
    j = sse::store_rows_as_columns(lerp_row, n, r, g, b, a);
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
    // loop below, it was a third of the pre-integrated re-composite's table reads on the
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
    // where four 16-byte ones were, and the front lerp on both at once (pre-integrated
    // re-composites spent nearly half their time in this function).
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

// Each segment's shade: the mean of its two ends' (`prev` before the first), the trapezoid
// rule; the back end's alone is a first-order error that cost more than pre-integration won.
inline void segment_shades(const float* __restrict shade, float prev, float* __restrict out, int n) {
    out[0] = 0.5f * (prev + shade[0]);
    for (int j = 1; j < n; ++j) out[j] = 0.5f * (shade[j - 1] + shade[j]);
}

// Interior-table composite terms, from the table's premultiplied, corrected rows (r, g, b,
// alpha) in place: rgb * shade, and 1 - alpha.
inline void interior_terms(const float* __restrict shade, float* __restrict r, float* __restrict g,
                           float* __restrict b, float* __restrict keep, int n) {
    for (int j = 0; j < n; ++j) {
        r[j] *= shade[j];
        g[j] *= shade[j];
        b[j] *= shade[j];
        keep[j] = 1.0f - keep[j];
    }
}

// General composite terms from classified rgb and opacity with matte weights `weight`:
// gamma = gamma0 + gamma1 B, opacity a (kept for the caller's fix-ups), the interior opacity
// correction by `Law` (the table is exact only below AlphaCorrection::kLimit), desaturation
// towards Rec.709 luma by B when `grey` (rgb is updated in place), and the premultiplied colour.
template <AlphaCorrection::Law Law>
inline void general_terms(const float* __restrict shade, const float* __restrict weight,
                          const float* __restrict opacity, float gamma0, float gamma1, bool grey,
                          const float* __restrict alpha_table, float* __restrict a, float* __restrict cr,
                          float* __restrict cg, float* __restrict cb, float* __restrict r, float* __restrict g,
                          float* __restrict b, float* __restrict keep, int n) {
    constexpr int alpha_size = AlphaCorrection::kSize;
    const float limit = AlphaCorrection::kLimit;
    const float alpha_scale = float(alpha_size) / limit;
    // Desaturation is luma + (rgb - luma) B, in its own loop so that scenes without it skip it.
    if (grey) {
        for (int j = 0; j < n; ++j) {
            const float luma = 0.2126f * cr[j] + 0.7152f * cg[j] + 0.0722f * cb[j];
            cr[j] = luma + (cr[j] - luma) * weight[j];
            cg[j] = luma + (cg[j] - luma) * weight[j];
            cb[j] = luma + (cb[j] - luma) * weight[j];
        }
    }
    for (int j = 0; j < n; ++j) {
        float aj = (gamma0 + gamma1 * weight[j]) * opacity[j];
        aj = aj > 0.0f ? aj : 0.0f;
        aj = aj > 1.0f ? 1.0f : aj;
        a[j] = aj;
        float alpha;
        if constexpr (Law == AlphaCorrection::Law::identity) {
            alpha = aj;
        } else if constexpr (Law == AlphaCorrection::Law::square_root) {
            alpha = 1.0f - std::sqrt(1.0f - aj);
        } else if constexpr (Law == AlphaCorrection::Law::fourth_root) {
            alpha = 1.0f - std::sqrt(std::sqrt(1.0f - aj));
        } else {
            const float y = (aj < limit ? aj : limit) * alpha_scale;
            const int k = int(y) < alpha_size - 1 ? int(y) : alpha_size - 1;
            alpha = alpha_table[k] + (alpha_table[k + 1] - alpha_table[k]) * (y - float(k));
        }
        const float w = alpha * shade[j];
        r[j] = cr[j] * w;
        g[j] = cg[j] * w;
        b[j] = cb[j] * w;
        keep[j] = 1.0f - alpha;
    }
}

}  // namespace lanes

// A cached chunk of n samples with B = 0 through the interior table (premultiplied, length-
// and mn-corrected), or the pre-integrated one, `prev` and `prev_shade` being the value and
// shade of the sample before the chunk.
template <class Sample>
void plain_lanes(const SampleCache& cache, const Sample* samples, int n, const CompositeTables& tables, float prev,
                 float prev_shade, ChunkLanes& out) {
    alignas(64) float value[ChunkLanes::kMax], shade[ChunkLanes::kMax], seg_shade[ChunkLanes::kMax];
    if (n <= 0) __builtin_unreachable();  // a chunk has samples (tells the compiler `value` is written)
    unpack_samples(cache, samples, n, value, shade);
    if (tables.preintegrated) {
        const PreintegrationTable& p = tables.pairs;
        lanes::pair_rows(prev, value, p, p.interior, out.r, out.g, out.b, out.keep, n);
        lanes::segment_shades(shade, prev_shade, seg_shade, n);
        lanes::interior_terms(seg_shade, out.r, out.g, out.b, out.keep, n);
    } else {
        lanes::table_rows(value, &tables.interior[0].x, tables.min, tables.scale, out.r, out.g, out.b, out.keep, n);
        lanes::interior_terms(shade, out.r, out.g, out.b, out.keep, n);
    }
    out.n = n;
}

// Samples [k0, k0 + n) of a ray in general, from their values and shades: the matte's B,
// gamma, desaturation, and the opacity correction for each segment's own length (the cut end
// segments are shorter). `in_seed_span` false says the samples lie outside the ray's seed span,
// where B = 0 exactly, so it is not evaluated. Pre-integrated, each sample's classification is
// its segment's equivalent one, from the value before it (`prev` before the first) to its own,
// its shade the mean of its ends' (`prev_shade` before the first), and B is taken at the
// middle of that segment (core/README.md, Classification).
inline void general_lanes(const RenderSetup& s, const RayState<float>& st, const float* value, const float* shade,
                          int k0, int n, const CompositeTables& tables, int last, bool in_seed_span, float prev,
                          float prev_shade, ChunkLanes& out) {
    constexpr int kMax = ChunkLanes::kMax;
    alignas(64) float t[kMax], b[kMax], a[kMax];
    alignas(64) float cr[kMax], cg[kMax], cb[kMax], opacity[kMax], shade_of_segment[kMax];
    const Matte& m = s.matte;
    if (m.active && in_seed_span) {
        if (tables.preintegrated) {
            for (int j = 0; j < n; ++j) {
                const int k = k0 + j;
                t[j] = k > 0 ? 0.5f * (st.midpoint(k - 1) + st.midpoint(k)) : st.midpoint(k);
            }
        } else {
            for (int j = 0; j < n; ++j) t[j] = st.midpoint(k0 + j);
        }
        st.matte.weights(t, value, n, b);
    } else {
        for (int j = 0; j < n; ++j) b[j] = 0.0f;
    }
    // Without enhancement gamma = 1; without desaturation the colour is kept.
    const float gamma0 = m.active && m.enhance ? float(m.mn) : 1.0f;
    const float gamma1 = m.active && m.enhance ? float(m.mx - m.mn) : 0.0f;
    if (tables.preintegrated) {
        const PreintegrationTable& p = tables.pairs;
        lanes::pair_rows(prev, value, p, p.equivalent, cr, cg, cb, opacity, n);
        lanes::segment_shades(shade, prev_shade, shade_of_segment, n);
        shade = shade_of_segment;
    } else {
        lanes::table_rows(value, s.table.raw(), s.table.index_min(), s.table.index_scale(), cr, cg, cb, opacity, n);
    }
    const AlphaCorrection& correction = *tables.interior_alpha;
    const bool grey = m.active && m.desaturate;
    const float* table = correction.table();
    using Law = AlphaCorrection::Law;
    switch (correction.law()) {
    case Law::identity:
        lanes::general_terms<Law::identity>(shade, b, opacity, gamma0, gamma1, grey, table, a, cr, cg, cb, out.r,
                                            out.g, out.b, out.keep, n);
        break;
    case Law::square_root:
        lanes::general_terms<Law::square_root>(shade, b, opacity, gamma0, gamma1, grey, table, a, cr, cg, cb, out.r,
                                               out.g, out.b, out.keep, n);
        break;
    case Law::fourth_root:
        lanes::general_terms<Law::fourth_root>(shade, b, opacity, gamma0, gamma1, grey, table, a, cr, cg, cb, out.r,
                                               out.g, out.b, out.keep, n);
        break;
    case Law::table:
        lanes::general_terms<Law::table>(shade, b, opacity, gamma0, gamma1, grey, table, a, cr, cg, cb, out.r, out.g,
                                         out.b, out.keep, n);
        break;
    }
    // The samples the interior correction does not serve: the end segments (shorter), and
    // nearly opaque ones when it is the table.
    const bool table_law = correction.law() == Law::table;
    // Pre-integrated, samples 0, 1 and last have segments of their own length (RayState::
    // preintegrated_exponent); plain, samples 0 and last.
    const bool pre = tables.preintegrated;
    const int first_full = pre ? 2 : 1;
    if (!table_law && k0 >= first_full && k0 + n - 1 < last) {
        out.n = n;
        return;
    }
    for (int j = 0; j < n; ++j) {
        const int k = k0 + j;
        if ((!table_law || a[j] < AlphaCorrection::kLimit) && k >= first_full && k != last) continue;
        const float e = pre ? st.preintegrated_exponent(k, last) : st.exponent(k);
        const float alpha = a[j] >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - a[j], e);
        const float w = alpha * shade[j];
        out.r[j] = cr[j] * w;
        out.g[j] = cg[j] * w;
        out.b[j] = cb[j] * w;
        out.keep[j] = 1.0f - alpha;
    }
    out.n = n;
}

// general_lanes for the cached chunk holding samples [k0, k0 + n) of a ray (`in_seed_span` as
// there: a ray's end chunks are general for their short segments, mostly away from the seeds).
template <class Sample>
void general_lanes(const RenderSetup& s, const RayState<float>& st, const SampleCache& cache, const Sample* samples,
                   int k0, int n, const CompositeTables& tables, int last, bool in_seed_span, float prev,
                   float prev_shade, ChunkLanes& out) {
    alignas(64) float value[ChunkLanes::kMax], shade[ChunkLanes::kMax];
    unpack_samples(cache, samples, n, value, shade);
    general_lanes(s, st, value, shade, k0, n, tables, last, in_seed_span, k0 > 0 ? prev : value[0],
                  k0 > 0 ? prev_shade : shade[0], out);
}

}  // namespace vs
