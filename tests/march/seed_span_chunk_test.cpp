// seed_span_chunk_composite (one pass in registers) against general_lanes and the scan it stands for, bit for bit.
#include <cstdint>
#include <array>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/march/chunk_lanes.h"
#include "core/march/seed_span_chunk.h"
#include "tests/test_support.h"

namespace vs {
namespace {

#if defined(__AVX2__) && defined(__FMA__)

constexpr int kMax = int(SampleCache::kChunk);

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// One matte and step to test the kernel under: the law follows the step (1, 0.5, 0.25 voxel).
struct Case {
    double step;
    bool enhance, desaturate, cue;
    std::vector<double> radii;  // the seeds', one per seed, in box diagonals; infinity: the whole volume
    // The paper's cut-away (facing the viewer): off, on, on for the data values of a band of the
    // head's range alone, or with r_cut = 0 (all of the front cut).
    enum class Cut { none, plane, selective, sharp } cut = Cut::none;
};

// A frame's pieces for small_head() under case c, seen through the image's central pixel.
struct Frame1 {
    Scene scene;  // the setup points to it
    std::unique_ptr<RenderSetup> setup;
    ShadeTable shades;
    CompositeTables tables;
    RayGeometry g;
    RayState<float> st;
    std::optional<DepthAlongRay<float>> depth;
    SampleCache cache;
};

std::unique_ptr<Frame1> frame_for(const Case& c) {
    auto f = std::make_unique<Frame1>();
    Scene& s = f->scene;
    s = testing::small_head_scene(16);
    s.sampling.step = c.step;
    s.lighting.depth_cue = c.cue;
    s.matte.enabled = true;
    s.matte.mn = 0.2;
    s.matte.mx = 1.0;
    s.matte.enhance_opacity = c.enhance;
    s.matte.desaturate = c.desaturate;
    const VolumePtr& head = testing::small_head();
    const Box box = data_box(*head);
    const glm::dvec3 centre = head->physical_space().world_from_grid(box.centre());
    const double diagonal = glm::length(box.hi - box.lo);
    for (std::size_t k = 0; k < c.radii.size(); ++k)
        s.matte.seeds.push_back({centre + glm::dvec3(0.02 * double(k), -0.03 * double(k), 0.01) * diagonal,
                                 c.radii[k] * diagonal});
    if (c.cut != Case::Cut::none) {
        s.cut.enabled = true;
        s.cut.facing = CutFacing::viewer;
        if (c.cut == Case::Cut::selective) s.cut.values = std::array<double, 2>{800.0, 1800.0};
        if (c.cut == Case::Cut::sharp) s.cut.r_cut = 0.0;
    }
    f->setup = make_render_setup(s, head);
    f->shades.prepare(f->setup->shader, f->setup->camera);
    f->setup->shade_table = &f->shades;
    build_composite_tables(*f->setup, f->tables);
    const Ray ray = f->setup->camera.pixel_ray(8, 8);
    f->g = f->setup->ray_geometry(ray);
    f->st = begin_ray<float>(*f->setup, ray, f->g);
    f->depth.emplace(*f->setup, ray);
    f->cache.allocate({}, 0, 0, 1, 16, f->setup->volume->range());
    return f;
}

// The two passes of the walk's general chunk: the samples dequantised and shaded by the table
// (unpack_samples, RaySampler::shade_codes), general_lanes in the seed span, then the recurrence.
ChunkComposite two_passes(const Frame1& f, const CachedSample16* samples, int k0) {
    alignas(64) float value[kMax], shade[kMax], depth[kMax];
    alignas(64) std::uint16_t code[kMax];
    for (int j = 0; j < kMax; ++j) {
        value[j] = f.cache.decode(samples[j].value);
        code[j] = samples[j].code;
        depth[j] = f.depth->at(f.st.midpoint(k0 + j));
    }
    f.shades.shade(code, depth, -f.st.dir, kMax, shade);
    ChunkLanes lanes;
    general_lanes(*f.setup, f.st, value, shade, k0, kMax, f.tables, int(f.g.n) - 1, true, 0.0f, 0.0f, lanes);
    return lanes.composite();
}

TEST(SeedSpanChunk, OnePassEqualsGeneralLanesBitForBit) {
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<Case> cases = {
        {0.5, true, false, false, {0.2}},           // the bench's scenes: the square-root law
        {0.5, true, false, true, {0.2}},            // the explorer's default: with the depth cue
        {1.0, true, true, false, {0.15, 0.3}},      // identity, desaturated, two seeds
        {0.25, false, false, true, {0.25}},         // fourth root, no enhancement
        {0.5, true, true, false, {0.1, 0.2, inf}},  // a seed over the whole volume: B = 1 everywhere
        {0.5, true, false, false, {0.2}, Case::Cut::plane},         // the cut-away
        {1.0, true, false, true, {0.2, 0.25}, Case::Cut::selective},  // the cut for some values alone
        {0.25, true, true, false, {0.3}, Case::Cut::sharp},           // the whole front cut
    };
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> any16(0, 0xFFFF), band(20000, 40000);
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
        const std::unique_ptr<Frame1> f = frame_for(cases[ci]);
        SCOPED_TRACE(::testing::Message() << "case " << ci);
        ASSERT_TRUE(seed_span_in_one_pass(*f->setup, f->tables));
        ASSERT_TRUE(f->st.matte.weights_in_lanes());
        // The whole chunks of the seed span away from the ray's end segments.
        std::vector<int> starts;
        for (int k0 = kMax; k0 + kMax <= int(f->g.n) - 1; k0 += kMax)
            if (f->st.touches_seeds(k0, k0 + kMax)) starts.push_back(k0);
        ASSERT_FALSE(starts.empty()) << "the central ray meets the seeds in whole chunks: " << f->g.n
                                     << " samples, span " << f->st.seed_lo << ".." << f->st.seed_hi;
        int weighted = 0;
        for (int trial = 0; trial < 400; ++trial) {
            const int k0 = starts[std::size_t(trial) % starts.size()];
            alignas(64) CachedSample16 samples[kMax];
            for (int j = 0; j < kMax; ++j) {
                const int q = trial % 3 == 0 ? any16(rng) : band(rng);
                samples[j] = {std::uint16_t(q), std::uint16_t(any16(rng) % normal_code::kCodes)};
            }
            if (trial % 7 == 0) samples[3].value = 0, samples[4].value = 0xFFFF;  // the cache's ends
            const ChunkComposite want = two_passes(*f, samples, k0);
            const ChunkComposite got =
                seed_span_chunk_composite(f->cache, samples, *f->setup, f->st, f->tables,
                                          lanes::EntryShades::of_ray(f->shades, *f->depth), k0);
            for (int c = 0; c < 3; ++c)
                ASSERT_TRUE(same_bits(got.colour[c], want.colour[c]))
                    << "trial " << trial << " channel " << c << ": " << got.colour[c] << " vs " << want.colour[c];
            ASSERT_TRUE(same_bits(got.trans, want.trans))
                << "trial " << trial << ": " << got.trans << " vs " << want.trans;
            weighted += want.trans < 0.9f ? 1 : 0;
        }
        EXPECT_GT(weighted, 20) << "chunks that composite to well below full transmittance were tested";
    }
}

// The frames and rays it does not serve take general_lanes: the table law, a cut that removes,
// no matte, more seeds on a ray than MatteAlongRay keeps in line.
TEST(SeedSpanChunk, FramesItCannotServeAreRefused) {
    const std::unique_ptr<Frame1> f = frame_for({0.5, true, false, false, {0.2}});
    CompositeTables table_law;
    RenderSetup odd_step = *f->setup;
    odd_step.step_voxels = 0.3;
    build_composite_tables(odd_step, table_law);
    EXPECT_FALSE(seed_span_in_one_pass(odd_step, table_law)) << "the table law";
    RenderSetup removing = *f->setup;
    removing.matte.cut = true;
    removing.matte.floor = 0.0;
    EXPECT_FALSE(seed_span_in_one_pass(removing, f->tables)) << "a cut that removes";
    MatteAlongRay crowded;
    crowded.reset(f->setup->matte, f->setup->camera.pixel_ray(8, 8));
    for (int k = 0; k <= MatteAlongRay::kInline; ++k) crowded.add(f->setup->matte.seeds[0]);
    EXPECT_FALSE(crowded.weights_in_lanes()) << "more seeds on the ray than kInline";
    RenderSetup off = *f->setup;
    off.matte.active = false;
    EXPECT_FALSE(seed_span_in_one_pass(off, f->tables)) << "no matte";
}

#else

TEST(SeedSpanChunk, OnePassEqualsGeneralLanesBitForBit) { GTEST_SKIP() << "the one-pass kernel needs AVX2 and FMA"; }

#endif

}  // namespace
}  // namespace vs
