// Pre-integrated classification: exact where the closed form is known, and consistent on every path.
#include <gtest/gtest.h>

#include "core/march/preintegration.h"
#include "core/maps/transfer_function.h"
#include "test_support.h"

namespace vs {
namespace {

using testing::ambient_scene;
using testing::constant_opacity;

// Opacity a0 per dt0 on [lo, hi] and 0 elsewhere, with edges 1e-4 of the range wide.
OpacityMapSettings band_opacity(double lo, double hi, double a0, double edge) {
    return {OpacityPoints{{-1e9, 0}, {lo - edge, 0}, {lo, a0}, {hi, a0}, {hi + edge, 0}, {1e9, 0}},
            OpacityInterpolation::linear};
}

// A volume whose value is its y index: linear along rays that run along y.
VolumePtr ramp_along_y(int ny) {
    std::vector<float> data(std::size_t(4) * ny * 4);
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < 4; ++x) data[(std::size_t(z) * ny + y) * 4 + x] = float(y);
    return std::make_shared<Volume>(4, ny, 4, glm::dvec3(1), std::move(data), ScalarType::f32, "ramp");
}

TEST(PreintegrationTable, StepFunctionMatchesTheClosedFormAtTheNodes) {
    // Value range [0, 255] over 256 nodes (a size the table is built at for this test): node i
    // is value i. Opacity a0 on [100.5, 140.5].
    const ValueRange range{0.0f, 255.0f};
    Scene s;
    s.opacity_map = band_opacity(100.5, 140.5, 0.3, 1e-4);
    const ClassificationTable table(s.colour_map, s.opacity_map, range);
    PreintegrationTable t;
    build_preintegration(table, range, 1.0f, 1.0f, false, t, 256);
    const double tau = -std::log(1.0 - 0.3);
    for (int f : {90, 100, 110, 139, 141, 150}) {
        for (int b : {80, 95, 101, 120, 145, 200}) {
            const double overlap = std::max(0.0, std::min(double(std::max(f, b)), 140.5) -
                                                     std::max(double(std::min(f, b)), 100.5));
            const double expected = 1.0 - std::exp(-tau * overlap / std::abs(b - f));
            // Exact but for the classification table's own interpolation, which moves each
            // edge by up to one of its entries (255 / 4095 here).
            const double edge = tau * (255.0 / (ClassificationTable::kSize - 1)) / std::abs(b - f);
            EXPECT_NEAR(t.lookup(t.equivalent, float(f), float(b)).w, expected, edge + 1e-5) << f << " -> " << b;
        }
    }
}

TEST(PreintegrationTable, SegmentOfOneValueIsThatValuesClassification) {
    const ValueRange range{0.0f, 1.0f};
    Scene s;
    s.opacity_map = {OpacityPoints{{0, 0}, {0.4, 0.6}, {1, 0.1}}, OpacityInterpolation::monotone_cubic};
    s.colour_map.explicit_keys() = {{0, {1, 0, 0}}, {1, {0, 0, 1}}};
    const ClassificationTable table(s.colour_map, s.opacity_map, range);
    PreintegrationTable t;
    build_preintegration(table, range, 1.0f, 0.5f, false, t);
    for (int i = 0; i < PreintegrationTable::kSize; i += 17) {
        const float v = float(i) / (PreintegrationTable::kSize - 1);
        const glm::vec4 c = table.lookup(v), e = t.lookup(t.equivalent, v, v);
        // To the residual's one-entry mean (4e-5 at the range's ends, where it is one-sided).
        EXPECT_NEAR(e.w, c.w, 1e-4) << v;
        EXPECT_NEAR(e.x, c.x, 1e-4) << v;
    }
}

TEST(PreintegrationTable, SegmentOfOneValueBetweenNodesIsThatValuesClassification) {
    // A band with edges far narrower than a node (a node is 1/127 of the range, the edges
    // 1/2000): between nodes a segment of one value classifies as a plain sample of it, to the
    // classification table's entry (the residual's mean is taken over one entry), not as the
    // classification resampled at the nodes.
    const ValueRange range{0.0f, 1.0f};
    Scene s;
    s.opacity_map = band_opacity(0.4003, 0.4604, 0.5, 5e-4);
    s.colour_map.explicit_keys() = {{0.40, {0.9, 0.3, 0.2}}, {0.46, {0.2, 0.5, 0.9}}};
    const ClassificationTable table(s.colour_map, s.opacity_map, range);
    for (bool grey : {false, true}) {
        PreintegrationTable t;
        build_preintegration(table, range, 0.8f, 0.5f, grey, t);
        double worst = 0.0;
        for (int i = 0; i <= 4000; ++i) {
            const float v = 0.38f + 0.1f * float(i) / 4000.0f;
            const glm::vec4 c = table.lookup(v), e = t.lookup(t.equivalent, v, v);
            const glm::vec4 ci = interior_entry(c, 0.8f, 0.5f, grey), ei = t.lookup(t.interior, v, v);
            for (int k = 0; k < 4; ++k) {
                worst = std::max({worst, std::abs(double(e[k]) - c[k]), std::abs(double(ei[k]) - ci[k])});
            }
        }
        // An edge rises 0.5 over 2 entries (5e-4 of the range, 4095 entries): a one-entry
        // mean is off by up to a quarter of that at the edge's ends (measured 0.06); without
        // the residual the error was the whole band edge, 0.5.
        EXPECT_LT(worst, 0.1) << "grey " << grey;
    }
}

// Rays along y through the ramp 0..31, ambient white, black background: pixel = 1 - T. The
// value moves 4 table nodes per voxel (a table resolves a segment whose values move by more
// than a node or two; real data moves far faster than a ramp over the whole range).
Scene ramp_scene(double step, bool preintegrated, bool cache) {
    Scene s = ambient_scene(2, 2);
    s.camera.eye_dir = {0, -1, 0};
    s.camera.up = {0, 0, 1};
    s.camera.height = 2.0;
    s.image.background = {0, 0, 0};
    s.opacity_map = band_opacity(10.3, 13.7, 0.4, 1e-4);
    s.sampling.step = step;
    s.sampling.preintegrated = preintegrated;
    s.render.cache = cache;
    return s;
}

TEST(Preintegration, LinearRampThroughAStepFunctionIsExact) {
    // The ray crosses 3.4 voxels of opacity 0.4 per voxel: T = 0.6^3.4, whatever the step
    // (to the classification table's entry, 31 / 4095 of a voxel at each edge: T moves 3e-3).
    const double expected = 1.0 - std::pow(0.6, 3.4);
    const VolumePtr ramp = ramp_along_y(32);
    for (double step : {2.0, 1.5, 1.0, 0.5}) {
        for (bool cache : {false, true}) {
            const Image pre = render_once(ramp_scene(step, true, cache), ramp).image;
            const Image plain = render_once(ramp_scene(step, false, cache), ramp).image;
            EXPECT_NEAR(pre.at(1, 1).x, expected, 3e-3) << "step " << step << " cache " << cache;
            // Plain sampling sees whole samples of the band: far off at these steps.
            if (step >= 1.0) {
                EXPECT_GT(std::abs(plain.at(1, 1).x - expected), 1e-2) << "step " << step;
            }
        }
    }
}

class PreintegratedSlab : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(PreintegratedSlab, StaysStepIndependent) {
    const auto [step, cache] = GetParam();
    const VolumePtr slab = make_uniform_phantom({8, 16, 8}, 3.0f);
    Scene s = ambient_scene(8, 8);
    s.camera.eye_dir = {0, -1, 0};
    s.camera.up = {0, 0, 1};
    s.camera.height = 6.0;
    s.sampling.step = step;
    s.sampling.preintegrated = true;
    s.render.cache = cache;
    s.opacity_map = constant_opacity(0.1);
    const RenderResult r = render_once(s, slab);
    const double expected = 1.0 - std::pow(0.9, 15.0);
    for (const auto& p : r.image.pixels) ASSERT_NEAR(p.x, expected, 1e-4) << "step " << step;
}

INSTANTIATE_TEST_SUITE_P(Steps, PreintegratedSlab,
                         ::testing::Combine(::testing::Values(2.0, 1.0, 0.5, 0.3, 0.1), ::testing::Bool()));

// The head phantom with a sharp skin band and bone, a seed with enhancement, desaturation and a
// cut: every general path (matte, gamma, cut factor, desaturation) and the plain one.
Scene matte_head(bool progressive) {
    Scene s = testing::small_head_scene(48);
    s.sampling.preintegrated = true;
    s.sampling.step = 1.0;
    s.opacity_map.explicit_points() = {{0, 0}, {760, 0}, {770, 0.4}, {830, 0.4}, {840, 0}, {1600, 0}, {2400, 0.5}};
    s.matte.enabled = true;
    s.matte.desaturate = true;
    s.matte.seeds = {{{32, 32, 16}, 14}};
    s.cut.enabled = true;
    s.render.progressive = progressive;
    return s;
}

TEST(Preintegration, CachedRecompositeMatchesFreshWithinOneLevel) {
    testing::expect_recomposite_matches_fresh(matte_head(false), testing::small_head(), 0.7, 0.3);
}

TEST(Preintegration, TogglingItRecompositesWithoutResampling) {
    RenderCaches caches;
    CancelToken never;
    Scene s = matte_head(false);
    s.sampling.preintegrated = false;
    render(s, testing::small_head(), caches, never);
    s.sampling.preintegrated = true;
    const RenderResult r = render(s, testing::small_head(), caches, never);
    EXPECT_EQ(r.stats.path, RenderPath::recomposite);
    EXPECT_LT(compare_images(r.image, testing::uncached_image(s, testing::small_head())).max_abs, 1.0 / 255);
}

TEST(Preintegration, OverlayEqualsAFullRecomposite) {
    Scene base = matte_head(false);
    Scene moved = base;
    moved.matte.seeds = {{{28, 36, 14}, 12}};
    testing::expect_overlay_equals_recomposite(base, moved, testing::small_head());
}

TEST(Preintegration, ProgressiveLevelsEndAtTheFullRender) {
    const Image progressive = render_once(matte_head(true), testing::small_head()).image;
    const Image direct = render_once(matte_head(false), testing::small_head()).image;
    EXPECT_LT(compare_images(progressive, direct).max_abs, 1.0 / 255);
}

TEST(Preintegration, SkippingStaysExact) {
    // Fresh with empty-space skipping (the cache off) against the cached walk, whose chunk
    // tests differ: both must keep every segment that crosses the thin skin band.
    Scene s = matte_head(false);
    s.matte.enabled = false;
    s.sampling.step = 2.0;
    const Image image = render_once(s, testing::small_head()).image;
    EXPECT_LT(compare_images(image, testing::uncached_image(s, testing::small_head())).max_abs, 1.0 / 255);
}

}  // namespace
}  // namespace vs
