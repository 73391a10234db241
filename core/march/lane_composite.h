// ChunkLanes: a chunk's per-sample composite terms, and the front-to-back recurrence over them.
#pragma once

#include <type_traits>

#include <glm/vec3.hpp>

#include "core/cache/sample_cache.h"
#include "core/march/ray_march.h"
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
    // FMAs wide. Only the carry between the four vectors is serial. Profiled, the four-run
    // recurrence takes over a third of the walk's own time (core/README.md, Compositing).
    ChunkComposite composite_scan() const {
        static_assert(kMax % 8 == 0, "whole vectors");
        Scan scan;
        for (int q = 0; q < kMax; q += 8)
            scan.add(_mm256_load_ps(r + q), _mm256_load_ps(g + q), _mm256_load_ps(b + q), _mm256_load_ps(keep + q));
        return scan.composite();
    }

    // composite_scan's recurrence, eight samples' terms at a time, front to back: for kernels
    // that make the terms in registers and composite them as they go.
    class Scan {
    public:
        [[gnu::always_inline]] void add(__m256 tr, __m256 tg, __m256 tb, __m256 tkeep) {
            const __m256 ones = _mm256_set1_ps(1.0f);
            const __m256i by1 = _mm256_setr_epi32(0, 0, 1, 2, 3, 4, 5, 6);
            const __m256i by2 = _mm256_setr_epi32(0, 0, 0, 1, 2, 3, 4, 5);
            const __m256i by4 = _mm256_setr_epi32(0, 0, 0, 0, 0, 1, 2, 3);
            // x shifted up by k lanes, ones shifted in.
            auto shifted = [&](__m256 x, __m256i by, auto low_lanes) {
                return _mm256_blend_ps(_mm256_permutevar8x32_ps(x, by), ones, decltype(low_lanes)::value);
            };
            using L1 = std::integral_constant<int, 0x01>;
            using L2 = std::integral_constant<int, 0x03>;
            using L4 = std::integral_constant<int, 0x0F>;
            __m256 p = tkeep;  // becomes the inclusive product within the vector
            p = _mm256_mul_ps(p, shifted(p, by1, L1{}));
            p = _mm256_mul_ps(p, shifted(p, by2, L2{}));
            p = _mm256_mul_ps(p, shifted(p, by4, L4{}));
            const __m256 in_front = _mm256_mul_ps(carry_, shifted(p, by1, L1{}));
            sr_ = _mm256_fmadd_ps(tr, in_front, sr_);
            sg_ = _mm256_fmadd_ps(tg, in_front, sg_);
            sb_ = _mm256_fmadd_ps(tb, in_front, sb_);
            carry_ = _mm256_mul_ps(carry_, _mm256_permutevar8x32_ps(p, _mm256_set1_epi32(7)));
        }
        // The terms added so far, composited in front of transmittance 1.
        [[gnu::always_inline]] ChunkComposite composite() const {
            auto sum = [](__m256 v) {
                __m128 x = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
                x = _mm_add_ps(x, _mm_movehl_ps(x, x));
                x = _mm_add_ss(x, _mm_shuffle_ps(x, x, 1));
                return _mm_cvtss_f32(x);
            };
            return {glm::vec3(sum(sr_), sum(sg_), sum(sb_)), _mm256_cvtss_f32(carry_)};
        }

    private:
        __m256 carry_ = _mm256_set1_ps(1.0f), sr_ = _mm256_setzero_ps(), sg_ = sr_, sb_ = sr_;
    };
#endif
};

}  // namespace vs
