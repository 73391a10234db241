// interior_chunk_composite (one pass in registers) against the two passes it stands for, bit for bit.
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/march/chunk_lanes.h"

namespace vs {
namespace {

#if defined(__AVX2__) && defined(__FMA__)

constexpr int kSize = ClassificationTable::kSize;
constexpr int kMax = int(SampleCache::kChunk);

// The two passes of a plain chunk shaded by its entries, as plain_lanes and the walk make them:
// the samples dequantised and shaded from the table (unpack_samples; with the cue, divided as
// Shader::depth_cue_lanes does at DepthAlongRay::at of the samples' midpoints), the interior
// rows (table_rows), the terms (interior_terms), then the recurrence (ChunkLanes::composite).
ChunkComposite two_passes(const SampleCache& cache, const CachedSample16* samples, const CompositeTables& tables,
                          const std::vector<float>& shades, const lanes::EntryShades& cue, const RayState<float>& st,
                          int k0) {
    alignas(64) float value[kMax], shade[kMax], depth[kMax];
    for (int j = 0; j < kMax; ++j) {
        value[j] = cache.decode(samples[j].value);
        shade[j] = shades[samples[j].code];
        depth[j] = cue.d0 + cue.rate * st.midpoint(k0 + j);
    }
    if (cue.cue) {
        Shader shader{};
        shader.k = double(cue.k);
        shader.depth_cue_lanes(depth, shade, kMax);
    }
    ChunkLanes lanes;
    lanes::table_rows(value, &tables.interior[0].x, tables.min, tables.scale, lanes.r, lanes.g, lanes.b, lanes.keep,
                      kMax);
    lanes::interior_terms(shade, lanes.r, lanes.g, lanes.b, lanes.keep, kMax);
    lanes.n = kMax;
    return lanes.composite();
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A cache over [-3, 9], an interior table over a narrower range (so that some values fall below
// and above the table and clamp to its ends) of random premultiplied rows, some transparent and
// some nearly opaque, and random shade entries.
struct RandomChunkTables {
    SampleCache cache;
    CompositeTables tables;
    std::vector<float> shades;
    explicit RandomChunkTables(std::mt19937& rng) : shades(normal_code::kCodes) {
        cache.allocate({}, 0, 0, 1, 16, ValueRange{-3.0, 9.0});
        tables.interior.resize(kSize);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (glm::vec4& row : tables.interior) {
            const float alpha = unit(rng) < 0.3f ? 0.0f : unit(rng);
            row = glm::vec4(unit(rng) * alpha, unit(rng) * alpha, unit(rng) * alpha, alpha);
        }
        tables.min = -1.0f;
        tables.scale = float(kSize - 1) / 8.0f;
        for (float& s : shades) s = 0.1f + 1.3f * unit(rng);
    }
};

TEST(InteriorChunk, OnePassEqualsTheTwoPassesBitForBit) {
    std::mt19937 rng(5);
    const RandomChunkTables random(rng);
    const SampleCache& cache = random.cache;
    const CompositeTables& tables = random.tables;
    const std::vector<float>& shades = random.shades;
    std::uniform_int_distribution<int> any16(0, 0xFFFF), band(20000, 24000);
    // A ray from t = -3.1 to 40.7 in steps of 0.37; its depth line crosses [0, 1] along it, so
    // the cue's clamps are met at both ends.
    RayState<float> st;
    st.t_in = -3.1f, st.t_out = 40.7f, st.t_grid = -3.25f, st.step = 0.37f;
    const float cue_k = 0.75f;
    int opaque_runs = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const bool cue = trial % 2 == 1;
        const lanes::EntryShades entries{shades.data(), cue, -0.2f, cue ? 0.031f : 0.0f, cue_k};
        const int k0 = int(SampleCache::kChunk) * (trial % 4);
        alignas(64) CachedSample16 samples[kMax];
        for (int j = 0; j < kMax; ++j) {
            // Some chunks vary little, as most do, some span the whole range.
            const int q = trial % 3 == 0 ? any16(rng) : band(rng);
            samples[j] = {std::uint16_t(q), std::uint16_t(any16(rng))};
        }
        if (trial % 7 == 0) samples[3].value = 0, samples[4].value = 0xFFFF;  // the cache's ends
        const ChunkComposite want = two_passes(cache, samples, tables, shades, entries, st, k0);
        const ChunkComposite got = cue ? interior_chunk_composite<true>(cache, samples, tables, entries, st, k0)
                                       : interior_chunk_composite<false>(cache, samples, tables, entries, st, k0);
        for (int c = 0; c < 3; ++c)
            ASSERT_TRUE(same_bits(got.colour[c], want.colour[c]))
                << "trial " << trial << (cue ? " (cue)" : "") << " channel " << c << ": " << got.colour[c] << " vs "
                << want.colour[c];
        ASSERT_TRUE(same_bits(got.trans, want.trans)) << "trial " << trial << ": " << got.trans << " vs " << want.trans;
        opaque_runs += want.trans < 0.5f ? 1 : 0;
    }
    EXPECT_GT(opaque_runs, 100) << "chunks that composite to well below full transmittance were tested";
}

// A chunk inside one label shown whole in colour: the two passes draw it with
// lanes::uniform_label_rows between the table read and the terms (plain_lanes through
// interior_label_rows), the one pass changes the rows as it reads them (UniformLabelRows).
TEST(InteriorChunk, OneLabelInColourEqualsTheTwoPassesBitForBit) {
    std::mt19937 rng(11);
    const RandomChunkTables random(rng);
    RayState<float> st;
    st.t_in = 0.0f, st.t_out = 40.0f, st.t_grid = 0.0f, st.step = 0.5f;
    const lanes::EntryShades entries{random.shades.data(), false, 0.0f, 0.0f, 1.0f};
    std::uniform_int_distribution<int> any16(0, 0xFFFF);
    constexpr std::uint16_t label = 3;
    for (const LabelColourMode mode : {LabelColourMode::replace, LabelColourMode::tint}) {
        std::vector<LabelLook> looks(5);
        looks[label].colour = glm::vec3(0.8f, 0.31f, 0.57f);
        const LabelLookup look(looks, mode);
        for (int trial = 0; trial < 300; ++trial) {
            alignas(64) CachedSample16 samples[kMax];
            for (int j = 0; j < kMax; ++j) samples[j] = {std::uint16_t(any16(rng)), std::uint16_t(any16(rng))};
            alignas(64) float value[kMax], shade[kMax];
            for (int j = 0; j < kMax; ++j) {
                value[j] = random.cache.decode(samples[j].value);
                shade[j] = random.shades[samples[j].code];
            }
            ChunkLanes lanes;
            const CompositeTables& t = random.tables;
            lanes::table_rows(value, &t.interior[0].x, t.min, t.scale, lanes.r, lanes.g, lanes.b, lanes.keep, kMax);
            lanes::uniform_label_rows(look, label, lanes.r, lanes.g, lanes.b, lanes.keep, kMax);
            lanes::interior_terms(shade, lanes.r, lanes.g, lanes.b, lanes.keep, kMax);
            lanes.n = kMax;
            const ChunkComposite want = lanes.composite();
            const ChunkComposite got = interior_chunk_composite<false>(random.cache, samples, t, entries, st, kMax,
                                                                       UniformLabelRows::of(look, label));
            for (int c = 0; c < 3; ++c)
                ASSERT_TRUE(same_bits(got.colour[c], want.colour[c]))
                    << (mode == LabelColourMode::replace ? "replace" : "tint") << ", trial " << trial << " channel "
                    << c << ": " << got.colour[c] << " vs " << want.colour[c];
            ASSERT_TRUE(same_bits(got.trans, want.trans)) << "trial " << trial;
        }
    }
}

#else

TEST(InteriorChunk, OnePassEqualsTheTwoPassesBitForBit) { GTEST_SKIP() << "the one-pass kernel needs AVX2 and FMA"; }

#endif

}  // namespace
}  // namespace vs
