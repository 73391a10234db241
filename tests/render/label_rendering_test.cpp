// Label maps drawn with the scan: hidden labels show nothing, edits of the look re-composite, every path agrees.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/io/phantoms.h"
#include "core/march/label_samples.h"
#include "core/render/cache_completion.h"
#include "core/render/picking.h"
#include "core/scene/scene_validation.h"
#include "core/view/camera.h"
#include "core/view/label_slice.h"
#include "test_support.h"

namespace vs {
namespace {

constexpr int kEdge = 33;  // the ball's grid; its centre voxel is 16
constexpr int kPixels = 40;

const VolumePtr& ball() {
    static const VolumePtr v = make_sphere_phantom({kEdge, kEdge, kEdge});
    return v;
}

// Labels by voxel: 1 left of the plane x = 15.5, 2 right of it, inside the ball (v >= 0.1,
// which holds every value the maps show), 0 outside it.
std::shared_ptr<const LabelVolume> make_halves() {
    const Volume& v = *ball();
    VoxelStorage storage = VoxelStorage::allocate(StorageType::u8, v.voxel_count());
    std::uint8_t* out = storage.mutable_as<std::uint8_t>();
    for (int k = 0; k < v.nz(); ++k)
        for (int j = 0; j < v.ny(); ++j)
            for (int i = 0; i < v.nx(); ++i) out[v.index(i, j, k)] = v.at(i, j, k) < 0.1f ? 0 : (i <= 15 ? 1 : 2);
    return std::make_shared<const LabelVolume>(v.dims(), std::move(storage), "halves");
}

std::shared_ptr<const LabelVolume> halves() {
    static const std::shared_ptr<const LabelVolume> map = make_halves();
    return map;
}

// A label layer the tests edit: the looks of labels 0 (unlabelled), 1 and 2, and the mode.
struct EditableLook {
    std::vector<LabelLook> styles;
    LabelColourMode mode = LabelColourMode::replace;
};
struct TestLayer {
    std::shared_ptr<const LabelVolume> map;
    EditableLook look;
    // The layer as the renderer takes it.
    std::shared_ptr<const LabelLayer> get() const {
        auto l = std::make_shared<LabelLayer>();
        l->map = map;
        l->look = LabelLookup(look.styles, look.mode);
        return l;
    }
};

// Both halves shown in their own colours, unlabelled voxels in the colour map's.
std::shared_ptr<TestLayer> layer() {
    auto l = std::make_shared<TestLayer>();
    l->map = halves();
    l->look.styles = {LabelLook{}, LabelLook{{1, 0, 0}, 1.0f}, LabelLook{{0, 0, 1}, 1.0f}};
    return l;
}

// A translucent ball seen along +y, white, ambient only: a pixel reads as accumulated opacity.
Scene ball_scene() {
    Scene s = testing::ambient_scene(kPixels, kPixels);
    s.opacity_map = {OpacityPoints{{0.0, 0.0}, {0.2, 0.0}, {0.3, 0.08}, {1.0, 0.12}}, OpacityInterpolation::linear};
    s.lighting.ka = 0.3;
    s.lighting.kd = 0.7;  // shaded, so the normal codes the cache holds matter too
    return s;
}

RenderPolicy with(const std::shared_ptr<TestLayer>& labels) {
    RenderPolicy p;
    p.labels = labels->get();
    return p;
}

RenderResult uncached(Scene s, const std::shared_ptr<TestLayer>& labels) {
    s.render.cache = false;
    RenderCaches caches;
    CancelToken never;
    return render(s, ball(), caches, never, {}, with(labels));
}

// The world x of image column u (orthographic rays along y: x is constant along each).
double column_x(const Scene& s, int u) {
    const Camera cam(s.camera, s.image.width, s.image.height, data_box(*ball()));
    return cam.pixel_ray(u, kPixels / 2).origin.x;
}

double alpha(const Image& im, int u, int v) {
    const glm::vec3 p = im.pixels[std::size_t(v) * std::size_t(im.width) + std::size_t(u)];
    return double(std::max({p.x, p.y, p.z}));
}

TEST(LabelMix, IsOneLabelInsideARegionAndMixesTwoAcrossTheirBoundary) {
    const LabelVolume& map = *halves();
    const LabelMix inside = label_mix_at<double>(map, {8.0, 16.0, 16.0});
    EXPECT_EQ(inside.first, 1);
    EXPECT_EQ(inside.second, 1);
    EXPECT_EQ(inside.share, 255);
    // A quarter of the way from voxel 15 to 16: label 1 carries three quarters of the weight.
    const LabelMix across = label_mix_at<double>(map, {15.25, 16.0, 16.0});
    EXPECT_EQ(across.first, 1);
    EXPECT_EQ(across.second, 2);
    EXPECT_EQ(across.share, 191);
    // The ball's grid is its world space (spacing 1, origin 0): the nearest voxel names the label.
    EXPECT_EQ(label_at(*ball(), map, {15.25, 16.0, 16.0}), std::optional<std::uint16_t>(1));
    EXPECT_EQ(label_at(*ball(), map, {15.75, 16.0, 16.0}), std::optional<std::uint16_t>(2));
}

// Hiding label 2 fades it over one voxel, as a trilinear sample fades a surface; nearest-voxel
// labels would drop from 1 to 0 in one step (the staircase).
TEST(LabelMix, AHiddenLabelFadesContinuouslyAcrossItsBoundary) {
    const LabelLookup look({LabelLook{}, LabelLook{{1, 1, 1}, 1.0f}, LabelLook{{1, 1, 1}, 0.0f}},
                           LabelColourMode::replace);
    double previous = -1.0, largest_jump = 0.0;
    for (double x = 14.0; x <= 17.0; x += 0.01) {
        const LabelMix m = label_mix_at<double>(*halves(), {x, 16.0, 16.0});
        glm::dvec3 colour(1.0);
        double opacity = 1.0;
        apply_label_mix(look, m.first, m.second, m.share, colour, opacity);
        if (previous >= 0.0) largest_jump = std::max(largest_jump, std::abs(opacity - previous));
        previous = opacity;
    }
    EXPECT_LT(largest_jump, 0.02);
    EXPECT_NEAR(previous, 0.0, 1e-12);
}

TEST(LabelRendering, AllLabelsShownWithTheirColoursOffIsTheRenderWithoutLabels) {
    auto l = layer();
    l->look.mode = LabelColourMode::off;
    const Scene s = ball_scene();
    EXPECT_LT(compare_images(uncached(s, l).image, testing::uncached_image(s, ball())).max_abs, 1.0 / 255);
}

TEST(LabelRendering, AHiddenLabelShowsNothingAndTheOthersAreUnchanged) {
    const Scene s = ball_scene();
    auto hidden = layer();
    hidden->look.styles[2].opacity = 0.0f;
    hidden->look.mode = LabelColourMode::off;
    const Image shown = testing::uncached_image(s, ball());
    for (const bool reference : {false, true}) {
        Scene r = s;
        r.render.reference = reference;
        const Image im = uncached(r, hidden).image;
        int checked_left = 0, checked_right = 0;
        for (int u = 0; u < kPixels; ++u) {
            const double x = column_x(s, u);
            for (int v = 0; v < kPixels; ++v) {
                // Rays through label 2 and air alone (where the air's voxels meet label 2's, the
                // air's share of a sample's weight shows: a few 1e-6 here).
                if (x > 17.0) {
                    EXPECT_LT(alpha(im, u, v), 1e-4) << "column " << u << " row " << v << " reference " << reference;
                    ++checked_right;
                } else if (x < 14.0 && !reference) {  // label 1 alone: as if no labels were drawn
                    EXPECT_NEAR(alpha(im, u, v), alpha(shown, u, v), 1.0 / 255) << "column " << u << " row " << v;
                    ++checked_left;
                }
            }
        }
        EXPECT_GT(checked_right, 100);
        if (!reference) {
            EXPECT_GT(checked_left, 100);
        }
    }
}

// Every edit of the look re-composites from the cache and equals an uncached render.
TEST(LabelRendering, EditsOfTheLookRecompositeAndMatchAnUncachedRender) {
    Scene s = ball_scene();
    RenderCaches caches;
    CancelToken never;
    auto base = layer();
    ASSERT_EQ(render(s, ball(), caches, never, {}, with(base)).stats.path, RenderPath::fresh);
    std::vector<std::shared_ptr<TestLayer>> edits;
    auto edit = [&](auto change) {
        auto l = std::make_shared<TestLayer>(*(edits.empty() ? base : edits.back()));
        change(l->look);
        edits.push_back(l);
    };
    edit([](EditableLook& k) { k.styles[1].opacity = 0.0f; });                 // hide
    edit([](EditableLook& k) { k.styles[2].colour = {0.2f, 0.9f, 0.3f}; });     // recolour
    edit([](EditableLook& k) { k.styles[2].opacity = 0.4f; });                  // opacity
    edit([](EditableLook& k) { k.mode = LabelColourMode::tint; });              // tint
    edit([](EditableLook& k) { k.styles[0].opacity = 0.0f; });                  // unlabelled hidden
    edit([](EditableLook& k) { k.styles[1].opacity = 1.0f; });                  // show again
    edit([](EditableLook& k) { k.mode = LabelColourMode::off; });
    for (std::size_t i = 0; i < edits.size(); ++i) {
        const RenderResult r = render(s, ball(), caches, never, {}, with(edits[i]));
        EXPECT_EQ(r.stats.path, RenderPath::recomposite) << "edit " << i;
        EXPECT_LT(compare_images(r.image, uncached(s, edits[i]).image).max_abs, 1.0 / 255) << "edit " << i;
    }
}

TEST(LabelRendering, HidingSamplesNothingAndShowingAgainIsALazyReveal) {
    Scene s = ball_scene();
    s.opacity_map = {OpacityPoints{{0.0, 0.0}, {0.2, 0.0}, {0.3, 1.0}, {1.0, 1.0}}, OpacityInterpolation::linear};
    RenderCaches caches;
    CancelToken never;
    auto front = layer();
    render(s, ball(), caches, never, {}, with(front));
    auto hidden = layer();
    hidden->look.styles[1].opacity = hidden->look.styles[2].opacity = 0.0f;
    // The opaque ball stopped every ray at its front: hiding it lets the rays run on, and the
    // walk samples what lies behind (nothing but air and the hidden ball here) as it goes.
    const RenderResult r = render(s, ball(), caches, never, {}, with(hidden));
    EXPECT_EQ(r.stats.path, RenderPath::recomposite);
    EXPECT_GT(r.stats.samples, 0u);
    EXPECT_LT(compare_images(r.image, uncached(s, hidden).image).max_abs, 1.0 / 255);
    const RenderResult back = render(s, ball(), caches, never, {}, with(front));
    EXPECT_EQ(back.stats.path, RenderPath::recomposite);
    EXPECT_EQ(back.stats.samples, 0u);
    EXPECT_LT(compare_images(back.image, uncached(s, front).image).max_abs, 1.0 / 255);
}

// Two bytes a stored sample: each chunk's palette of labels and its samples' places and shares.
TEST(LabelRendering, TheCacheGrowsByTwoBytesAStoredSample) {
    Scene s = ball_scene();
    s.image.width = s.image.height = 320;
    CancelToken never;
    RenderCaches plain_caches, labelled_caches;
    const RenderResult plain = render(s, ball(), plain_caches, never);
    const RenderResult labelled = render(s, ball(), labelled_caches, never, {}, with(layer()));
    // Slots are handed out in runs per thread, so the two may hold a few runs more or less.
    ASSERT_GT(plain.stats.samples_cached, 500000u);
    EXPECT_NEAR(double(labelled.stats.samples_cached) / double(plain.stats.samples_cached), 1.0, 0.01);
    auto per_sample = [](const RenderStats& st) { return double(st.cache_bytes) / double(st.samples_cached); };
    const double growth = per_sample(labelled.stats) - per_sample(plain.stats);
    EXPECT_LE(growth, 2.1);  // blocks of 1024 slots: the last is part empty
    EXPECT_GE(growth, 1.9);
}

TEST(LabelRendering, ANewLabelMapOrNoneResamples) {
    const Scene s = ball_scene();
    RenderCaches caches;
    CancelToken never;
    render(s, ball(), caches, never, {}, with(layer()));
    auto other = layer();
    other->map = make_halves();  // the same labels, another map
    EXPECT_EQ(render(s, ball(), caches, never, {}, with(other)).stats.path, RenderPath::fresh);
    EXPECT_EQ(render(s, ball(), caches, never).stats.path, RenderPath::fresh);
    EXPECT_EQ(render(s, ball(), caches, never, {}, with(other)).stats.path, RenderPath::fresh);
}

TEST(LabelRendering, AnOverlayWithLabelsEqualsTheFullRecomposite) {
    Scene base = ball_scene();
    base.matte.enabled = true;
    base.matte.mn = 0.3;
    base.matte.seeds = {{glm::dvec3(12, 16, 16), 6.0}};
    Scene moved = base;
    moved.matte.seeds[0].position = {20, 16, 18};
    auto l = layer();
    l->look.styles[2].opacity = 0.5f;
    CancelToken never;
    RenderCaches overlay_caches, full_caches;
    render(base, ball(), overlay_caches, never, {}, with(l));
    const RenderResult overlay = render(moved, ball(), overlay_caches, never, {}, with(l));
    render(base, ball(), full_caches, never, {}, with(l));
    Scene full = moved;
    full.render.overlay = false;
    const RenderResult recomposite = render(full, ball(), full_caches, never, {}, with(l));
    ASSERT_EQ(overlay.stats.path, RenderPath::overlay);
    ASSERT_EQ(recomposite.stats.path, RenderPath::recomposite);
    EXPECT_EQ(compare_images(overlay.image, recomposite.image).max_abs, 0.0);
    EXPECT_LT(compare_images(overlay.image, uncached(moved, l).image).max_abs, 1.0 / 255);
}

TEST(LabelRendering, PreintegratedAndEightBitCachesMatchUncachedRenders) {
    for (const bool pre : {false, true}) {
        for (const int bits : {8, 16}) {
            Scene s = ball_scene();
            s.sampling.preintegrated = pre;
            s.sampling.value_bits = bits;
            s.sampling.step = 0.9;
            auto l = layer();
            auto hidden = layer();
            hidden->look.styles[1].opacity = 0.0f;
            CancelToken never;
            RenderCaches caches;
            const RenderResult fill = render(s, ball(), caches, never, {}, with(l));
            EXPECT_LT(compare_images(fill.image, uncached(s, l).image).max_abs, 1.0 / 255) << pre << " " << bits;
            const RenderResult edit = render(s, ball(), caches, never, {}, with(hidden));
            EXPECT_EQ(edit.stats.path, RenderPath::recomposite);
            EXPECT_LT(compare_images(edit.image, uncached(s, hidden).image).max_abs, 1.0 / 255) << pre << " " << bits;
        }
    }
}

TEST(LabelRendering, AfterIdleCompletionShowingAHiddenLabelSamplesNothing) {
    Scene s = ball_scene();
    auto hidden = layer();
    hidden->look.styles[2].opacity = 0.0f;
    hidden->look.styles[1].opacity = 0.0f;
    CancelToken never;
    RenderCaches caches;
    render(s, ball(), caches, never, {}, with(hidden));
    const CompletionStats done = complete_sample_cache(s, ball(), caches, never, with(hidden));
    EXPECT_TRUE(done.completed);
    const auto shown = layer();
    const RenderResult r = render(s, ball(), caches, never, {}, with(shown));
    EXPECT_EQ(r.stats.path, RenderPath::recomposite);
    EXPECT_EQ(r.stats.samples, 0u);
    EXPECT_LT(compare_images(r.image, uncached(s, shown).image).max_abs, 1.0 / 255);
}

// A seed restricted to label 1 emphasises label 1 near it and leaves label 2 as if it were not
// there; a cut that keeps label 2 removes only label 1 in front of its plane.
TEST(LabelRendering, ASeedOnOneLabelAndACutByLabelsActOnlyWhereTheirLabelsAre) {
    Scene none = ball_scene();
    none.matte.enabled = true;
    none.matte.mn = 0.2;
    Scene seeded = none;
    seeded.matte.seeds = {{glm::dvec3(16, 16, 16), 14.0}};
    seeded.matte.seeds[0].label = 1;
    const auto l = layer();
    const Image without = uncached(none, l).image, with_seed = uncached(seeded, l).image;
    int right = 0, left_brighter = 0;
    for (int u = 0; u < kPixels; ++u) {
        const double x = column_x(none, u);
        for (int v = 0; v < kPixels; ++v) {
            if (x > 17.0) {
                EXPECT_NEAR(alpha(with_seed, u, v), alpha(without, u, v), 1e-6) << u << " " << v;
                ++right;
            } else if (x < 14.0 && x > 6.0) {
                left_brighter += alpha(with_seed, u, v) > alpha(without, u, v) + 0.01 ? 1 : 0;
            }
        }
    }
    EXPECT_GT(right, 100);
    EXPECT_GT(left_brighter, 50);
    // Cached, after the seed without its label, the restricted seed is an overlay.
    Scene unrestricted = seeded;
    unrestricted.matte.seeds[0].label = 0;
    RenderCaches caches;
    CancelToken never;
    render(unrestricted, ball(), caches, never, {}, with(l));
    const RenderResult overlay = render(seeded, ball(), caches, never, {}, with(l));
    EXPECT_EQ(overlay.stats.path, RenderPath::overlay);
    EXPECT_LT(compare_images(overlay.image, with_seed).max_abs, 1.0 / 255);

    Scene cut = seeded;
    cut.matte.seeds[0].label = 0;
    cut.cut.enabled = true;
    cut.cut.floor = 0.0;
    cut.cut.normal = {0, 1, 0};  // away from the viewer: the front half of the ball is cut
    Scene kept = cut;
    kept.cut.keep_labels = {2};
    const Image all_cut = uncached(cut, l).image, some_cut = uncached(kept, l).image;
    const Image uncut = uncached(unrestricted, l).image;
    int right_kept = 0, left_cut = 0;
    for (int u = 0; u < kPixels; ++u) {
        const double x = column_x(none, u);
        for (int v = kPixels / 2 - 2; v <= kPixels / 2 + 2; ++v) {
            if (x > 18.0 && x < 26.0) {
                EXPECT_NEAR(alpha(some_cut, u, v), alpha(uncut, u, v), 1e-6) << u << " " << v;
                right_kept += alpha(all_cut, u, v) < alpha(uncut, u, v) - 0.005 ? 1 : 0;
            } else if (x < 14.0 && x > 6.0) {
                EXPECT_NEAR(alpha(some_cut, u, v), alpha(all_cut, u, v), 1e-6) << u << " " << v;
                left_cut += 1;
            }
        }
    }
    EXPECT_GT(right_kept, 5);  // the cut does remove label 2 where nothing keeps it
    EXPECT_GT(left_cut, 10);
    const RenderResult cached = render(kept, ball(), caches, never, {}, with(l));
    EXPECT_LT(compare_images(cached.image, some_cut).max_abs, 1.0 / 255);
}

TEST(LabelRendering, PickingPassesThroughAHiddenLabel) {
    Scene s = ball_scene();
    s.opacity_map = {OpacityPoints{{0.0, 0.0}, {0.2, 0.0}, {0.3, 1.0}, {1.0, 1.0}}, OpacityInterpolation::linear};
    auto hidden = layer();
    hidden->look.styles[2].opacity = 0.0f;
    int u = 0;
    while (u < kPixels && column_x(s, u) < 20.0) ++u;
    ASSERT_LT(u, kPixels);
    EXPECT_TRUE(pick_surface(s, ball(), u + 0.5, kPixels / 2 + 0.5).has_value());
    EXPECT_FALSE(pick_surface(s, ball(), u + 0.5, kPixels / 2 + 0.5, 0.5, hidden->get().get()).has_value());
}

TEST(LabelRendering, ALabelMapOffTheVolumesGridIsRefusedByName) {
    auto l = std::make_shared<TestLayer>();
    VoxelStorage storage = VoxelStorage::allocate(StorageType::u8, 8);
    l->map = std::make_shared<const LabelVolume>(glm::ivec3(2, 2, 2), std::move(storage), "tiny");
    try {
        uncached(ball_scene(), l);
        FAIL() << "a label map of another grid was drawn";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("not on the volume's grid"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace vs
