// Per-sample composite terms from classified samples: segment shades, interior terms, and the general matte and opacity correction.
#pragma once

#include <cmath>

#include "core/march/composite_tables.h"

namespace vs {

namespace lanes {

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

}  // namespace vs
