// Eight samples' midpoints and shades in registers, for the one-pass chunk kernels: the shade table's entries, and the depth cue.
#pragma once

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

#include "core/march/ray_march.h"
#include "core/march/shade_table.h"

namespace vs::lanes {

// RayState::midpoint of samples k .. k + 7 of the ray (the FMAs the compiler makes of
// t_grid + step i), so the same bits.
[[gnu::always_inline]] inline __m256 eight_midpoints(const RayState<float>& st, int k) {
    const __m256i i = _mm256_add_epi32(_mm256_set1_epi32(k), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const __m256 step = _mm256_set1_ps(st.step), grid = _mm256_set1_ps(st.t_grid);
    const __m256 start = _mm256_max_ps(_mm256_fmadd_ps(step, _mm256_cvtepi32_ps(i), grid), _mm256_set1_ps(st.t_in));
    const __m256 end = _mm256_min_ps(
        _mm256_fmadd_ps(step, _mm256_cvtepi32_ps(_mm256_add_epi32(i, _mm256_set1_epi32(1))), grid),
        _mm256_set1_ps(st.t_out));
    return _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_add_ps(start, end));
}

// What a ray's samples are shaded with where the shade is the table's entry (no per-ray
// highlight: ShadeTable::entry_per_code): the entries by normal code and, with the depth cue,
// the ray's depth line and k, so S = entry / (clamp(d0 + rate t, 0, 1) + k) as ShadeTable::shade
// and Shader::depth_cue_lanes make it.
struct EntryShades {
    const float* entries = nullptr;
    bool cue = false;
    float d0 = 0.0f, rate = 0.0f, k = 1.0f;

    // A ray's, from the frame's table and the ray's depth line.
    static EntryShades of_ray(const ShadeTable& table, const DepthAlongRay<float>& depth) {
        return {table.entries(), table.depth_cue(), depth.d0, depth.rate, table.cue_k()};
    }

    // The shades of eight samples from their packed 16-bit records (value low, normal code
    // high), at midpoints t (read only with the cue, which `Cue` must say is on). The entries
    // are eight scalar loads from the 256 KB table: a gather measured the same. The cue is a
    // template argument so that kernels without it test nothing per vector (a test there
    // measured 4% more CPU time per re-composite).
    template <bool Cue>
    [[gnu::always_inline]] __m256 of(__m256i packed, __m256 t) const {
        alignas(32) int code[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(code), _mm256_srli_epi32(packed, 16));
        const __m256 s = _mm256_setr_ps(entries[code[0]], entries[code[1]], entries[code[2]], entries[code[3]],
                                        entries[code[4]], entries[code[5]], entries[code[6]], entries[code[7]]);
        if constexpr (!Cue) return s;
        __m256 d = _mm256_fmadd_ps(_mm256_set1_ps(rate), t, _mm256_set1_ps(d0));
        d = _mm256_min_ps(_mm256_max_ps(d, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
        return _mm256_div_ps(s, _mm256_add_ps(d, _mm256_set1_ps(k)));
    }
};

}  // namespace vs::lanes
#endif
