// A cached chunk composited in two passes: its per-sample terms (plain or general), then the recurrence (lane_composite.h).
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "core/cache/sample_cache.h"
#include "core/march/composite_tables.h"
#include "core/march/label_samples.h"
#include "core/march/lane_composite.h"
#include "core/march/lane_shades.h"
#include "core/march/lane_tables.h"
#include "core/march/lane_terms.h"
#include "core/march/ray_march.h"
#include "core/march/ray_sampler.h"
#include "core/march/render_setup.h"
#include "core/march/seed_blend_lanes.h"

namespace vs {

// Dequantised values and shades of the n samples of one cached chunk, samples [k0, k0 + n) of
// the ray `sampler` samples: the shades from their normal codes through the frame's table.
template <class Sample>
inline void unpack_samples(const SampleCache& cache, const RaySampler& sampler, const Sample* samples, int k0, int n,
                           float* value, float* shade) {
    alignas(64) std::uint16_t code[ChunkLanes::kMax];
    for (int j = 0; j < n; ++j) {
        const Sample s = samples[j];
        value[j] = cache.decode(s.value);
        code[j] = s.code;
    }
    sampler.shade_codes(k0, code, n, shade);
}

// The interior-table rows in `out` of n samples of values `value` drawn with their labels (see
// plain_lanes). Not inlined: the unlabelled chunks' loop stays as it was without labels.
[[gnu::noinline]] inline void interior_label_rows(const RenderSetup& setup, const CompositeTables& tables,
                                                  const LabelMixes& mixes, const float* value, ChunkLanes& out, int n) {
    const LabelLookup& look = setup.labels->look;
    if (lanes::one_label(mixes, n) && label_fits_interior_table(look, mixes, 0))
        return lanes::uniform_label_rows(look, mixes.first[0], out.r, out.g, out.b, out.keep, n);
    const AlphaCorrection& correction = *tables.interior_alpha;
    for (int j = 0, end = 0; j < n; j = end) {
        end = j + 1;
        if (label_fits_interior_table(look, mixes, j)) {
            // The run of samples inside this label takes its rows in one call: a chunk across a
            // label boundary is mostly such runs (sample by sample, this was 29% of a labelled
            // re-composite).
            while (end < n && mixes.first[end] == mixes.first[j] && mixes.share[end] == 255) ++end;
            lanes::uniform_label_rows(look, mixes.first[j], out.r + j, out.g + j, out.b + j, out.keep + j, end - j);
            continue;
        }
        const glm::vec4 c = setup.table.lookup(value[j]);
        glm::vec3 rgb(c);
        float a = c.w;
        apply_label_mix(look, mixes.first[j], mixes.second[j], mixes.share[j], rgb, a);
        const glm::vec4 row = interior_entry(glm::vec4(rgb, a), tables.gamma0, tables.grey,
                                             [&](float x) { return correction.corrected(x); });
        out.r[j] = row.x;
        out.g[j] = row.y;
        out.b[j] = row.z;
        out.keep[j] = row.w;
    }
}

// A cached chunk of n samples with B = 0 through the interior table (premultiplied, length-
// and mn-corrected), or the pre-integrated one, `prev` and `prev_shade` being the value and
// shade of the sample before the chunk; the chunk holds samples [k0, k0 + n) of `sampler`'s ray.
// With `labels` (the chunk's samples' labels: pre-integrated, only ones labels_fit_interior_table
// accepted), each row is drawn with its sample's label (pre-integrated: the segment's back
// sample's); a sample the table cannot serve (across labels, or of a label of fractional
// opacity) gets an entry of its own, from its classification drawn with its labels (`setup`:
// the frame's).
template <class Sample>
void plain_lanes(const SampleCache& cache, const RaySampler& sampler, const Sample* samples, int k0, int n,
                 const CompositeTables& tables, float prev, float prev_shade, ChunkLanes& out,
                 const RenderSetup* setup = nullptr, const LabelMixes* labels = nullptr) {
    alignas(64) float value[ChunkLanes::kMax], shade[ChunkLanes::kMax], seg_shade[ChunkLanes::kMax];
    if (n <= 0) __builtin_unreachable();  // a chunk has samples (tells the compiler `value` is written)
    unpack_samples(cache, sampler, samples, k0, n, value, shade);
    if (tables.preintegrated) {
        const PreintegrationTable& p = tables.pairs;
        lanes::pair_rows(prev, value, p, p.interior, out.r, out.g, out.b, out.keep, n);
        if (labels) lanes::label_rows(setup->labels->look, *labels, out.r, out.g, out.b, out.keep, n);
        lanes::segment_shades(shade, prev_shade, seg_shade, n);
        lanes::interior_terms(seg_shade, out.r, out.g, out.b, out.keep, n);
    } else {
        lanes::table_rows(value, &tables.interior[0].x, tables.min, tables.scale, out.r, out.g, out.b, out.keep, n);
        if (labels) interior_label_rows(*setup, tables, *labels, value, out, n);
        lanes::interior_terms(shade, out.r, out.g, out.b, out.keep, n);
    }
    out.n = n;
}

#if defined(__AVX2__) && defined(__FMA__)
// Whether a frame's whole chunks can composite in one pass at all: no pre-integration, and
// shades that are the shade table's entries, with the depth cue where it is on
// (lanes::EntryShades).
inline bool chunks_in_one_pass(const RenderSetup& s, const CompositeTables& tables) {
    return !tables.preintegrated && s.shade_table && s.shade_table->entry_per_code();
}

// The interior rows as the table gives them.
struct TableRowsAsTheyAre {
    [[gnu::always_inline]] void operator()(__m256&, __m256&, __m256&, __m256&) const {}
};

// plain_lanes and ChunkLanes::composite in one pass, for a whole chunk of 16-bit samples with
// no labels and no pre-integration, shaded by their shade-table entries (with the depth cue
// where it is on: lanes::EntryShades): most of what a re-composite composites. The chunk holds
// samples [k0, k0 + kChunk) of the ray `st` (its midpoints are read only for the cue). Eight
// samples at a time are dequantised, read from the interior table, shaded and composited in
// registers, where the two passes write and read six arrays between three calls. The same
// arithmetic in the same order, so the same bits (tests/march/interior_chunk_test.cpp). `Cue`
// says whether shades.cue is on; `change` alters each vector's rows (r, g, b, alpha) as they
// are read, as UniformLabelRows does for a chunk inside one label.
template <bool Cue, class RowChange = TableRowsAsTheyAre>
[[gnu::always_inline]] inline ChunkComposite interior_chunk_composite(const SampleCache& cache,
                                                                      const CachedSample16* samples,
                                                                      const CompositeTables& tables,
                                                                      const lanes::EntryShades& shades,
                                                                      const RayState<float>& st, int k0,
                                                                      const RowChange& change = {}) {
    static_assert(sizeof(CachedSample16) == 4, "a sample is one 32-bit lane: value low, code high");
    const __m256 step = _mm256_set1_ps(cache.decode_step()), low = _mm256_set1_ps(cache.decode_min());
    const __m256 ones = _mm256_set1_ps(1.0f);
    const __m256i low_half = _mm256_set1_epi32(0xFFFF);
    const float* rows = &tables.interior[0].x;
    // Stage by stage over the chunk's four vectors, not vector by vector: each vector's chain
    // of table reads is long, and its neighbours' independent chains, next to it in program
    // order, fill the core's wait.
    constexpr int kVectors = ChunkLanes::kMax / 8;
    __m256 r[kVectors], g[kVectors], b[kVectors], a[kVectors], shade[kVectors];
#pragma GCC unroll 4
    for (int v = 0; v < kVectors; ++v) {
        const __m256i s = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(samples + 8 * v));
        const __m256 value = _mm256_fmadd_ps(_mm256_cvtepi32_ps(_mm256_and_si256(s, low_half)), step, low);
        alignas(32) int row[8];
        const __m256 f = lanes::eight_table_coordinates(value, tables.min, tables.scale, row);
        lanes::lerp_eight_rows(rows, row, f, r[v], g[v], b[v], a[v]);
        change(r[v], g[v], b[v], a[v]);
        shade[v] = shades.of<Cue>(s, Cue ? lanes::eight_midpoints(st, k0 + 8 * v) : _mm256_setzero_ps());
    }
    ChunkLanes::Scan scan;
#pragma GCC unroll 4
    for (int v = 0; v < kVectors; ++v)
        scan.add(_mm256_mul_ps(r[v], shade[v]), _mm256_mul_ps(g[v], shade[v]), _mm256_mul_ps(b[v], shade[v]),
                 _mm256_sub_ps(ones, a[v]));
    return scan.composite();
}

// lanes::uniform_label_rows of a label shown whole (opacity 1) in colour, on eight rows in
// registers: its colour in place of the map's (replace) or times it (tint).
struct UniformLabelRows {
    glm::vec3 colour;
    bool replace;
    static UniformLabelRows of(const LabelLookup& look, std::uint16_t label) {
        return {look.look(label).colour, look.colour_mode() == LabelColourMode::replace};
    }
    [[gnu::always_inline]] void operator()(__m256& r, __m256& g, __m256& b, const __m256& a) const {
        const __m256 cr = _mm256_set1_ps(colour.x), cg = _mm256_set1_ps(colour.y), cb = _mm256_set1_ps(colour.z);
        r = _mm256_mul_ps(cr, replace ? a : r);
        g = _mm256_mul_ps(cg, replace ? a : g);
        b = _mm256_mul_ps(cb, replace ? a : b);
    }
};
#endif

// Samples [k0, k0 + n) of a ray in general, from their values and shades: the matte's B,
// gamma, desaturation, and the opacity correction for each segment's own length (the cut end
// segments are shorter). `in_seed_span` false says the samples lie outside the ray's seed span,
// where B = 0 exactly, so it is not evaluated. Pre-integrated, each sample's classification is
// its segment's equivalent one, from the value before it (`prev` before the first) to its own,
// its shade the mean of its ends' (`prev_shade` before the first), and B is taken at the
// middle of that segment (core/README.md, Classification). With a label map drawn, `labels`
// holds the samples' labels (each segment drawn with its back sample's).
inline void general_lanes(const RenderSetup& s, const RayState<float>& st, const float* value, const float* shade,
                          int k0, int n, const CompositeTables& tables, int last, bool in_seed_span, float prev,
                          float prev_shade, ChunkLanes& out, const LabelLanes& labels = {}) {
    constexpr int kMax = ChunkLanes::kMax;
    alignas(64) float t[kMax], b[kMax], a[kMax];
    alignas(64) float cr[kMax], cg[kMax], cb[kMax], opacity[kMax], shade_of_segment[kMax];
    const Matte& m = s.matte;
    const bool matte_here = m.active && in_seed_span;
    if (matte_here) {
        if (tables.preintegrated) {
            for (int j = 0; j < n; ++j) {
                const int k = k0 + j;
                t[j] = k > 0 ? 0.5f * (st.midpoint(k - 1) + st.midpoint(k)) : st.midpoint(k);
            }
        } else {
            for (int j = 0; j < n; ++j) t[j] = st.midpoint(k0 + j);
        }
        if (!m.blends()) st.matte.weights(t, value, n, b);
    } else {
        for (int j = 0; j < n; ++j) b[j] = 0.0f;
    }
    // Without enhancement gamma = 1; without desaturation the colour is kept.
    float gamma0 = m.active && m.enhance ? float(m.mn) : 1.0f;
    float gamma1 = m.active && m.enhance ? float(m.mx - m.mn) : 0.0f;
    if (tables.preintegrated) {
        const PreintegrationTable& p = tables.pairs;
        lanes::pair_rows(prev, value, p, p.equivalent, cr, cg, cb, opacity, n);
        lanes::segment_shades(shade, prev_shade, shade_of_segment, n);
        shade = shade_of_segment;
    } else {
        lanes::table_rows(value, s.table.raw(), s.table.index_min(), s.table.index_scale(), cr, cg, cb, opacity, n);
    }
    if (matte_here && m.blends()) {
        // The seeds' own maps and the cut's floor: gamma(B, C) is folded into the opacity.
        lanes::blend_seed_lanes(s, st, t, value, prev, tables.preintegrated, n, cr, cg, cb, opacity, b, labels);
        gamma0 = 1.0f;
        gamma1 = 0.0f;
    }
    // Labels scale the opacity (and colour) a sample classified to, whatever the maps were.
    if (s.labels && labels) lanes::label_terms(s.labels->look, labels, cr, cg, cb, opacity, n);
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
        // A segment of no length adds nothing, however opaque (a part's lead sample).
        const float alpha = !(e > 0.0f) ? 0.0f : a[j] >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - a[j], e);
        const float w = alpha * shade[j];
        out.r[j] = cr[j] * w;
        out.g[j] = cg[j] * w;
        out.b[j] = cb[j] * w;
        out.keep[j] = 1.0f - alpha;
    }
    out.n = n;
}

// general_lanes for the cached chunk holding samples [k0, k0 + n) of a ray (`in_seed_span` as
// there: a ray's end chunks are general for their short segments, mostly away from the seeds),
// with `labels`, the chunk's samples' labels, where the frame draws a label map.
template <class Sample>
void general_lanes(const RenderSetup& s, const RayState<float>& st, const SampleCache& cache,
                   const RaySampler& sampler, const Sample* samples, int k0, int n, const CompositeTables& tables,
                   int last, bool in_seed_span, float prev, float prev_shade, ChunkLanes& out,
                   const LabelMixes* labels = nullptr) {
    alignas(64) float value[ChunkLanes::kMax], shade[ChunkLanes::kMax];
    unpack_samples(cache, sampler, samples, k0, n, value, shade);
    general_lanes(s, st, value, shade, k0, n, tables, last, in_seed_span, k0 > 0 ? prev : value[0],
                  k0 > 0 ? prev_shade : shade[0], out, labels ? LabelLanes(*labels) : LabelLanes());
}

}  // namespace vs
