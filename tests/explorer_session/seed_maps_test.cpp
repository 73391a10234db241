// Seeds with their own maps in the explorer: planting gives a seed its focus maps, the seed list's
// toggle drops or restores them, and the Maps panel's target follows its seed.
#include <gtest/gtest.h>

#include "core/maps/transfer_function.h"
#include "core/seeds/focus_maps.h"
#include "core/view/camera.h"
#include "core/volume/trilinear.h"
#include "test_support.h"
#include "ui/session/seed_maps.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

// The brain of the head phantom: 1035, where small_head_scene's global maps are transparent.
glm::dvec3 brain(const Volume& v) { return world_box(v).centre(); }

TEST(SeedMaps, PlantingGivesTheSeedAFocusBandAroundTheValueUnderItAndEditsIt) {
    Scene s = small_head_scene(8);
    const Volume& v = *small_head();
    SeedTool t;
    const glm::dvec3 p = brain(v);
    plant_focused_seed(s, v, t, p);
    ASSERT_EQ(s.matte.seeds.size(), 1u);
    const Seed& seed = s.matte.seeds[0];
    ASSERT_TRUE(seed.opacity_map && seed.colour_map);
    EXPECT_TRUE(s.matte.enabled);
    EXPECT_EQ(t.selected, 0);
    EXPECT_EQ(maps_target(s, t), 0) << "the Maps panel edits the new seed's maps";
    const double under = double(sample_trilinear(v, v.physical_space().grid_from_world(p) / v.spacing()));
    EXPECT_EQ(OpacityFunction(s.opacity_map, v.range())(under), 0.0) << "the global maps hide the brain";
    EXPECT_GT(OpacityFunction(*seed.opacity_map, v.range())(under), 0.1) << "the seed's own map shows it";
    EXPECT_EQ(s.opacity_map, small_head_scene(8).opacity_map) << "the global maps stay";
}

TEST(SeedMaps, UseGlobalMapsDropsTheSeedsOwnAndOwnMapsGivesThemBack) {
    Scene s = small_head_scene(8);
    const Volume& v = *small_head();
    SeedTool t;
    plant_focused_seed(s, v, t, brain(v));
    const Seed planted = s.matte.seeds[0];
    EXPECT_TRUE(use_global_maps(s, 0));
    EXPECT_FALSE(has_own_maps(s.matte.seeds[0]));
    EXPECT_EQ(maps_target(s, t), -1) << "a seed without its own maps cannot be edited as one";
    EXPECT_FALSE(use_global_maps(s, 0)) << "nothing to drop";
    EXPECT_FALSE(use_global_maps(s, 3));
    EXPECT_TRUE(give_focus_maps(s, v, 0));
    EXPECT_EQ(s.matte.seeds[0], planted) << "the same focus maps for the same place";
    EXPECT_FALSE(give_focus_maps(s, v, 1));
}

TEST(SeedMaps, TheMapsTargetFollowsItsSeedThroughDeletes) {
    Scene s = small_head_scene(8);
    const Volume& v = *small_head();
    SeedTool t;
    for (int i = 0; i < 3; ++i) plant_focused_seed(s, v, t, brain(v) + glm::dvec3(4.0 * i, 0, 0));
    t.maps_seed = 2;
    ASSERT_TRUE(delete_seed(s, t, 0));
    EXPECT_EQ(maps_target(s, t), 1) << "the same seed, one place earlier";
    ASSERT_TRUE(delete_seed(s, t, 1));
    EXPECT_EQ(maps_target(s, t), -1) << "its seed is gone: the global maps";
    t.maps_seed = 7;
    EXPECT_EQ(maps_target(s, t), -1) << "out of range";
    EXPECT_EQ(maps_target_label(s, t, -1), "Global maps");
    EXPECT_EQ(maps_target_label(s, t, 0), "Seed 2's maps") << "the seed's stable number, not its place";
}

TEST(SeedMaps, EditsGoToTheTargetsMapAndASeedWithoutOneGetsItsOwn) {
    Scene s = small_head_scene(8);
    s.matte.seeds = {{glm::dvec3(0.0), 5.0}};
    OpacityMapSettings a;
    a.source = OpacityPoints{{0, 0.5}, {2400, 0.5}};
    EXPECT_EQ(target_opacity_map(s, 0), s.opacity_map) << "no own map: the editors show the global one";
    set_target_opacity_map(s, 0, a);
    EXPECT_EQ(s.matte.seeds[0].opacity_map, a);
    EXPECT_EQ(s.opacity_map, small_head_scene(8).opacity_map);
    EXPECT_EQ(target_colour_map(s, 0), s.colour_map);
    set_target_opacity_map(s, -1, a);
    EXPECT_EQ(s.opacity_map, a);
    ColourMapSettings c;
    c.source = ColourKeys{{0, {0, 1, 0}}};
    set_target_colour_map(s, 0, c);
    EXPECT_EQ(target_colour_map(s, 0), c);
    EXPECT_NE(s.colour_map, c);
}

TEST(SeedMaps, TheSwatchIsTheSeedsColourWhereItsOpacityPeaks) {
    Scene s = small_head_scene(8);
    const Volume& v = *small_head();
    SeedTool t;
    plant_focused_seed(s, v, t, brain(v));
    const auto swatch = seed_swatch(s, 0, v.range());
    ASSERT_TRUE(swatch);
    const glm::dvec3 palette = seed_palette_colour(0);  // the focus colour at the band's centre
    EXPECT_NEAR(swatch->x, palette.x, 1e-6);
    EXPECT_NEAR(swatch->y, palette.y, 1e-6);
    EXPECT_NEAR(swatch->z, palette.z, 1e-6);
    use_global_maps(s, 0);
    EXPECT_FALSE(seed_swatch(s, 0, v.range()));
}

}  // namespace
}  // namespace vs::testing
