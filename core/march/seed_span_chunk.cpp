// The seed-span chunk's one pass: eight samples at a time through general_lanes' arithmetic and the scan.
#include "core/march/seed_span_chunk.h"

#include <stdexcept>

#include "core/march/chunk_lanes.h"

namespace vs {

#if defined(__AVX2__) && defined(__FMA__)

bool seed_span_in_one_pass(const RenderSetup& s, const CompositeTables& tables) {
    return chunks_in_one_pass(s, tables) && s.matte.active && !s.matte.blends() && tables.interior_alpha &&
           tables.interior_alpha->law() != AlphaCorrection::Law::table;
}

namespace {

// lanes::general_terms' opacity correction for a closed law.
template <AlphaCorrection::Law Law>
[[gnu::always_inline]] inline __m256 corrected(__m256 a) {
    const __m256 ones = _mm256_set1_ps(1.0f);
    if constexpr (Law == AlphaCorrection::Law::identity) return a;
    if constexpr (Law == AlphaCorrection::Law::square_root)
        return _mm256_sub_ps(ones, _mm256_sqrt_ps(_mm256_sub_ps(ones, a)));
    if constexpr (Law == AlphaCorrection::Law::fourth_root)
        return _mm256_sub_ps(ones, _mm256_sqrt_ps(_mm256_sqrt_ps(_mm256_sub_ps(ones, a))));
    static_assert(Law != AlphaCorrection::Law::table, "the table law is not closed");
}

template <AlphaCorrection::Law Law, bool Grey, bool Cue>
ChunkComposite composite_chunk(const SampleCache& cache, const CachedSample16* samples, const RenderSetup& s,
                               const RayState<float>& st, const lanes::EntryShades& shades, int k0) {
    static_assert(sizeof(CachedSample16) == 4, "a sample is one 32-bit lane: value low, code high");
    const Matte& m = s.matte;
    // As general_lanes: without enhancement gamma = 1.
    const __m256 gamma0 = _mm256_set1_ps(m.enhance ? float(m.mn) : 1.0f);
    const __m256 gamma1 = _mm256_set1_ps(m.enhance ? float(m.mx - m.mn) : 0.0f);
    const __m256 step = _mm256_set1_ps(cache.decode_step()), low = _mm256_set1_ps(cache.decode_min());
    const __m256 zero = _mm256_setzero_ps(), ones = _mm256_set1_ps(1.0f);
    const __m256i low_half = _mm256_set1_epi32(0xFFFF);
    const float* rows = s.table.raw();
    // Stage by stage over the chunk's four vectors, not vector by vector: each vector's chain
    // (the falloff polynomials' nine FMAs, the table reads, a square root) is long, and its
    // neighbours' independent chains, next to it in program order, fill the core's wait.
    constexpr int kVectors = ChunkLanes::kMax / 8;
    __m256i packed[kVectors];
    __m256 value[kVectors], t[kVectors], b[kVectors];
    __m256 cr[kVectors], cg[kVectors], cb[kVectors], opacity[kVectors], shade[kVectors];
#pragma GCC unroll 4
    for (int v = 0; v < kVectors; ++v) {
        packed[v] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(samples + 8 * v));
        value[v] = _mm256_fmadd_ps(_mm256_cvtepi32_ps(_mm256_and_si256(packed[v], low_half)), step, low);
        // B at the samples' midpoints (a selective cut reads their values).
        t[v] = lanes::eight_midpoints(st, k0 + 8 * v);
        b[v] = st.matte.weights_of_eight(t[v], value[v]);
    }
#pragma GCC unroll 4
    for (int v = 0; v < kVectors; ++v) {
        // The classification (lanes::table_rows of the setup's table).
        alignas(32) int row[8];
        const __m256 f = lanes::eight_table_coordinates(value[v], s.table.index_min(), s.table.index_scale(), row);
        lanes::lerp_eight_rows(rows, row, f, cr[v], cg[v], cb[v], opacity[v]);
        shade[v] = shades.of<Cue>(packed[v], t[v]);
    }
    ChunkLanes::Scan scan;
#pragma GCC unroll 4
    for (int v = 0; v < kVectors; ++v) {
        if constexpr (Grey) {  // towards Rec.709 luma by B
            const __m256 luma = _mm256_fmadd_ps(
                _mm256_set1_ps(0.0722f), cb[v],
                _mm256_fmadd_ps(_mm256_set1_ps(0.2126f), cr[v], _mm256_mul_ps(_mm256_set1_ps(0.7152f), cg[v])));
            cr[v] = _mm256_fmadd_ps(_mm256_sub_ps(cr[v], luma), b[v], luma);
            cg[v] = _mm256_fmadd_ps(_mm256_sub_ps(cg[v], luma), b[v], luma);
            cb[v] = _mm256_fmadd_ps(_mm256_sub_ps(cb[v], luma), b[v], luma);
        }
        // gamma(B) times the opacity, clamped to [0, 1], then corrected for the segment.
        __m256 a = _mm256_mul_ps(_mm256_fmadd_ps(gamma1, b[v], gamma0), opacity[v]);
        a = _mm256_min_ps(_mm256_max_ps(a, zero), ones);
        const __m256 alpha = corrected<Law>(a);
        const __m256 w = _mm256_mul_ps(alpha, shade[v]);
        scan.add(_mm256_mul_ps(cr[v], w), _mm256_mul_ps(cg[v], w), _mm256_mul_ps(cb[v], w), _mm256_sub_ps(ones, alpha));
    }
    return scan.composite();
}

template <AlphaCorrection::Law Law>
ChunkComposite composite_chunk(const SampleCache& cache, const CachedSample16* samples, const RenderSetup& s,
                               const RayState<float>& st, const lanes::EntryShades& shades, int k0) {
    if (shades.cue)
        return s.matte.desaturate ? composite_chunk<Law, true, true>(cache, samples, s, st, shades, k0)
                                  : composite_chunk<Law, false, true>(cache, samples, s, st, shades, k0);
    return s.matte.desaturate ? composite_chunk<Law, true, false>(cache, samples, s, st, shades, k0)
                              : composite_chunk<Law, false, false>(cache, samples, s, st, shades, k0);
}

}  // namespace

ChunkComposite seed_span_chunk_composite(const SampleCache& cache, const CachedSample16* samples,
                                         const RenderSetup& s, const RayState<float>& st,
                                         const CompositeTables& tables, const lanes::EntryShades& shades,
                                         int k0) {
    using Law = AlphaCorrection::Law;
    switch (tables.interior_alpha->law()) {
    case Law::identity: return composite_chunk<Law::identity>(cache, samples, s, st, shades, k0);
    case Law::square_root: return composite_chunk<Law::square_root>(cache, samples, s, st, shades, k0);
    case Law::fourth_root: return composite_chunk<Law::fourth_root>(cache, samples, s, st, shades, k0);
    case Law::table: break;
    }
    throw std::logic_error("seed_span_chunk_composite: the table law needs general_lanes (seed_span_in_one_pass)");
}

#endif

}  // namespace vs
