// Overlay rendering equals a full re-composite; progressive levels end in the same image.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <utility>

#include "core/render/overlay_region.h"
#include "test_support.h"

namespace vs {
namespace {

Scene head_scene() {
    Scene s = testing::small_head_scene(64);
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.3, -1, 0.2));
    s.matte.enabled = true;
    s.matte.mn = 0.2;
    s.matte.mx = 1.5;
    return s;
}

// A scene rendered twice, on caches of its own each: as the explorer does (overlays on) and as
// a full re-composite (render.overlay off), which an overlay must equal.
struct OverlayAndFull {
    RenderCaches overlay_caches, full_caches;
    CancelToken never;
    std::pair<RenderResult, RenderResult> render_both(const Scene& s) {
        Scene full = s;
        full.render.overlay = false;
        RenderResult o = render(s, testing::small_head(), overlay_caches, never);
        return {std::move(o), render(full, testing::small_head(), full_caches, never)};
    }
};

TEST(Overlay, EqualsAFullRecompositeForRandomSeedEdits) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(0, 1);
    Scene s = head_scene();
    s.matte.seeds = {{{128, 128, 128}, 40}};
    s.cut.enabled = true;
    s.cut.normal = glm::normalize(glm::dvec3(0.3, 1, 0.2));
    OverlayAndFull both;
    both.render_both(s);
    int overlays = 0;
    for (int step = 0; step < 100; ++step) {
        auto random_position = [&] {
            // Mostly inside the 256 mm head box, sometimes near its faces or well outside.
            return glm::dvec3(u(rng), u(rng), u(rng)) * 340.0 - 42.0;
        };
        const double op = u(rng);
        if ((op < 0.3 || s.matte.seeds.empty()) && s.matte.seeds.size() < 4)
            s.matte.seeds.push_back({random_position(), 5 + 60 * u(rng)});
        else if (op < 0.5 && !s.matte.seeds.empty())
            s.matte.seeds.erase(s.matte.seeds.begin() + std::ptrdiff_t(u(rng) * double(s.matte.seeds.size())));
        else if (op < 0.75)
            s.matte.seeds[std::size_t(u(rng) * double(s.matte.seeds.size()))].position = random_position();
        else
            s.matte.seeds[std::size_t(u(rng) * double(s.matte.seeds.size()))].radius = 2 + 80 * u(rng);
        const auto [o, f] = both.render_both(s);
        overlays += o.stats.path == RenderPath::overlay;
        ASSERT_EQ(f.stats.path, RenderPath::recomposite);
        ASSERT_LE(compare_images(o.image, f.image).max_abs, 1e-6) << "step " << step;
    }
    EXPECT_EQ(overlays, 100);
}

// A walk keeps each ray's composite in front of its seed span and a later overlay starts there
// when its own span lies behind it: a seed stepped along the line of sight, away from the eye
// (prefixes used and kept further back) and back past where it started (prefixes that now lie
// in the span, which must not be used), gives the full re-composite's bits, plain and
// pre-integrated.
class OverlayPrefix : public ::testing::TestWithParam<bool> {};

TEST_P(OverlayPrefix, SeedSteppedAlongTheLineOfSightGivesTheFullRecompositesBits) {
    Scene s = head_scene();
    s.sampling.preintegrated = GetParam();
    const glm::dvec3 centre(128, 128, 128), away = -s.camera.eye_dir;
    s.matte.seeds = {{centre, 25}};
    OverlayAndFull both;
    both.render_both(s);
    const double offsets[] = {8, 16, 32, 48, 64, 24, -16, -64, -100, 0, 60, -90};
    for (double offset : offsets) {
        s.matte.seeds[0].position = centre + away * offset;
        const auto [o, f] = both.render_both(s);
        ASSERT_EQ(o.stats.path, RenderPath::overlay);
        ASSERT_EQ(compare_images(o.image, f.image).max_abs, 0.0) << "seed at offset " << offset;
    }
}

INSTANTIATE_TEST_SUITE_P(PlainAndPreintegrated, OverlayPrefix, ::testing::Bool());

TEST(Overlay, RecomputesOnlyPixelsNearTheChangedSeed) {
    Scene s = head_scene();
    s.matte.seeds = {{{100, 80, 150}, 20}};
    RenderCaches caches;
    CancelToken never;
    render(s, testing::small_head(), caches, never);
    s.matte.seeds[0].position = {110, 80, 150};
    const RenderResult r = render(s, testing::small_head(), caches, never);
    EXPECT_EQ(r.stats.path, RenderPath::overlay);
    EXPECT_GT(r.stats.pixels_recomputed, 0u);
    EXPECT_LT(r.stats.pixels_recomputed, std::uint64_t(64 * 64 / 4));
}

TEST(Overlay, SphereBoundsHoldTheSphereImage) {
    CameraSettings c;
    c.eye_dir = glm::normalize(glm::dvec3(0.2, -1, 0.4));
    c.height = 100.0;
    const Box box{glm::dvec3(0), glm::dvec3(100)};
    for (Projection p : {Projection::orthographic, Projection::perspective}) {
        c.projection = p;
        const Camera cam(c, 80, 60, box);
        const glm::dvec3 centre(40, 55, 60);
        const Rect r = sphere_screen_bounds(cam, centre, 12.0, 80, 60);
        for (int y = 0; y < 60; ++y)
            for (int x = 0; x < 80; ++x) {
                double a, b;
                if (ray_sphere_interval(cam.pixel_ray(x, y), centre, 12.0, a, b) && (p == Projection::orthographic || b > 0)) {
                    EXPECT_TRUE(x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) << x << "," << y;
                }
            }
    }
}

// An overlay paints over the previous image in place. Cancelled after its first level, it
// leaves that image half painted, so the next render must not reuse it: neither when the seed
// goes back (which would otherwise look "unchanged") nor when the move is made again.
TEST(Overlay, CancelledOverlayLeavesNoHalfPaintedImage) {
    Scene s = head_scene();
    s.render.progressive = true;
    s.matte.seeds = {{{128, 100, 128}, 50}};
    RenderCaches caches;
    CancelToken never;
    const Image before = render(s, testing::small_head(), caches, never).image;
    Scene moved = s;
    moved.matte.seeds[0].position = {150, 100, 120};
    const Image after = render(moved, testing::small_head(), caches, never).image;
    render(s, testing::small_head(), caches, never);
    CancelToken cancel;
    EXPECT_THROW(render(moved, testing::small_head(), caches, cancel,
                        [&](const Image&, const LevelReport&) { cancel.cancel(); }),
                 RenderCancelled);
    EXPECT_EQ(compare_images(render(s, testing::small_head(), caches, never).image, before).max_abs, 0.0);
    EXPECT_THROW(render(moved, testing::small_head(), caches, cancel,
                        [&](const Image&, const LevelReport&) { cancel.cancel(); }),
                 RenderCancelled);
    cancel.reset();
    EXPECT_EQ(compare_images(render(moved, testing::small_head(), caches, cancel).image, after).max_abs, 0.0);
}

class Progressive : public ::testing::TestWithParam<bool> {};

TEST_P(Progressive, FinalLevelEqualsANonProgressiveRender) {
    const bool cache = GetParam();
    Scene s = head_scene();
    s.matte.seeds = {{{128, 100, 128}, 50}};
    s.render.cache = cache;
    s.render.progressive = true;
    std::vector<int> strides;
    RenderCaches caches;
    CancelToken never;
    const RenderResult p = render(s, testing::small_head(), caches, never,
                                  [&](const Image&, const LevelReport& l) { strides.push_back(l.stride); });
    EXPECT_EQ(strides, (std::vector<int>{4, 2, 1}));
    Scene flat = s;
    flat.render.progressive = false;
    EXPECT_EQ(compare_images(p.image, render_once(flat, testing::small_head()).image).max_abs, 0.0);
    if (!cache) return;
    // The overlay region refines the same way and ends equal too.
    s.matte.seeds[0].position = {140, 100, 120};
    strides.clear();
    const RenderResult o = render(s, testing::small_head(), caches, never,
                                  [&](const Image&, const LevelReport& l) { strides.push_back(l.stride); });
    EXPECT_EQ(o.stats.path, RenderPath::overlay);
    EXPECT_EQ(strides, (std::vector<int>{4, 2, 1}));
    RenderCaches other;
    flat = s;
    render(flat, testing::small_head(), other, never);
    EXPECT_LE(compare_images(o.image, render(flat, testing::small_head(), other, never).image).max_abs, 1e-6);
}

TEST_P(Progressive, FirstLevelIsCoarseBlocks) {
    Scene s = head_scene();
    s.render.cache = GetParam();
    s.render.progressive = true;
    s.matte.enabled = false;
    RenderCaches caches;
    CancelToken never;
    Image first;
    render(s, testing::small_head(), caches, never, [&](const Image& im, const LevelReport& l) {
        if (l.stride == 4) first = im;
    });
    ASSERT_EQ(first.width, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) ASSERT_EQ(first.at(x, y), first.at(x / 4 * 4, y / 4 * 4));
}

// A filling render draws its first level uncached (a preview) and fills those pixels at the
// next level; the preview differs from the final pixels of its grid only by the cache's
// quantisation.
TEST_P(Progressive, FirstLevelShowsTheFinalPixelsOfItsGrid) {
    Scene s = head_scene();
    s.render.cache = GetParam();
    s.render.progressive = true;
    s.matte.seeds = {{{128, 100, 128}, 50}};
    RenderCaches caches;
    CancelToken never;
    Image first;
    const RenderResult r = render(s, testing::small_head(), caches, never, [&](const Image& im, const LevelReport& l) {
        if (l.stride == 4) first = im;
    });
    Image grid_first(16, 16), grid_final(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            grid_first.at(x, y) = first.at(4 * x, 4 * y);
            grid_final.at(x, y) = r.image.at(4 * x, 4 * y);
        }
    const ImageError e = compare_images(grid_first, grid_final);
    std::printf("first level against the final grid pixels: max %.3g, rms %.3g\n", e.max_abs, e.rmse);
    if (!GetParam()) {
        EXPECT_EQ(e.max_abs, 0.0);  // the same uncached samples
        return;
    }
    EXPECT_GT(e.max_abs, 0.0);  // the preview really is uncached
    EXPECT_LE(e.max_abs, 1e-3);  // measured 2.8e-6 (16-bit cache)
    EXPECT_LE(e.rmse, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(CachedAndFresh, Progressive, ::testing::Bool());

}  // namespace
}  // namespace vs
