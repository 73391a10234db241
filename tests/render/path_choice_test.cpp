// The choice of a frame's path from its keys, the sample cache's key and the last frame alone.
#include <gtest/gtest.h>

#include "core/render/path_choice.h"
#include "test_support.h"

namespace vs {
namespace {

// A scene with the matte on and one seed, the keys of its frame, and a last frame that
// composited exactly this scene.
struct Fixture {
    Scene scene = testing::small_head_scene(16);
    FrameKeys now;
    LastFrame last;
    Fixture() {
        scene.matte.enabled = true;
        scene.matte.seeds = {{{30, 30, 15}, 10}};
        now = frame_keys(scene, *testing::small_head());
        last = {true, now, scene.matte.seeds, {}};
    }
    RenderPath path(bool use_cache = true) const { return choose_path(scene, use_cache, &now.samples, last, now); }
};

TEST(PathChoice, TheSameSceneAgainIsUnchanged) {
    const Fixture f;
    EXPECT_EQ(f.path(), RenderPath::unchanged);
}

TEST(PathChoice, TheReferenceModeAlwaysTakesItsOwnPath) {
    Fixture f;
    f.scene.render.reference = true;
    EXPECT_EQ(f.path(), RenderPath::reference);
    EXPECT_EQ(f.path(false), RenderPath::reference);
}

TEST(PathChoice, WithoutAMatchingCompleteCacheTheFrameIsFresh) {
    Fixture f;
    EXPECT_EQ(f.path(false), RenderPath::fresh) << "the cache may not be used";
    EXPECT_EQ(choose_path(f.scene, true, nullptr, f.last, f.now), RenderPath::fresh) << "no complete cache";
    SampleKey other = f.now.samples;
    other.camera.eye_dir = {1, 0, 0};
    EXPECT_EQ(choose_path(f.scene, true, &other, f.last, f.now), RenderPath::fresh) << "a cache of another view";
}

TEST(PathChoice, MovedSeedsAreAnOverlayWhereOverlaysAndTheMatteAreOn) {
    Fixture f;
    f.scene.matte.seeds[0].position.x += 5;
    EXPECT_EQ(f.path(), RenderPath::overlay);
    f.scene.render.overlay = false;
    EXPECT_EQ(f.path(), RenderPath::recomposite);
    f.scene.render.overlay = true;
    f.scene.matte.enabled = false;
    EXPECT_EQ(f.path(), RenderPath::recomposite);
}

TEST(PathChoice, ANewCompositeOrNoUsableLastFrameRecomposites) {
    Fixture f;
    f.now.composite.colour_keys[0].rgb = {1, 0, 0};
    EXPECT_EQ(f.path(), RenderPath::recomposite) << "other maps";
    f.scene.matte.seeds.clear();
    EXPECT_EQ(f.path(), RenderPath::recomposite) << "other maps and other seeds";
    Fixture g;
    g.last.valid = false;
    EXPECT_EQ(g.path(), RenderPath::recomposite) << "the last frame was cancelled";
    Fixture h;
    h.last.keys.samples.width = 8;
    EXPECT_EQ(h.path(), RenderPath::recomposite) << "the last frame was of other samples";
}

// The cache holds normal codes, not shades: lighting is part of the composite, so any lighting
// edit keeps the samples and re-composites (an edit of seeds and lighting together too).
TEST(PathChoice, ALightingEditRecompositesFromTheSamples) {
    Fixture f;
    Scene lit = f.scene;
    lit.lighting.ks = 0.6;
    const FrameKeys now = frame_keys(lit, *testing::small_head());
    EXPECT_EQ(now.samples, f.now.samples);
    EXPECT_EQ(choose_path(lit, true, &f.now.samples, f.last, now), RenderPath::recomposite);
    lit.matte.seeds[0].position.x += 5;
    EXPECT_EQ(choose_path(lit, true, &f.now.samples, f.last, now), RenderPath::recomposite);
}

}  // namespace
}  // namespace vs
