// The seed edits every pane and key uses, and their one rule for which seed is selected after.
#include <gtest/gtest.h>

#include "test_support.h"
#include "ui/session/seed_edits.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

double selected_x(Scene& s, const SeedTool& t) { return selected_seed(s, t) ? selected_seed(s, t)->position.x : -1; }

TEST(SeedEdits, AddingSelectsTheNewSeedAndTurnsTheMatteOn) {
    Scene s = scene_with_seeds(2);
    s.matte.enabled = false;
    SeedTool t{0, 7.0};
    add_seed(s, t, {9, 9, 9});
    ASSERT_EQ(s.matte.seeds.size(), 3u);
    EXPECT_EQ(t.selected, 2);
    EXPECT_EQ(s.matte.seeds[2].radius, 7.0);
    EXPECT_TRUE(s.matte.enabled);
}

TEST(SeedEdits, PlantingMovesTheSelectedSeedOrAddsOne) {
    Scene s = scene_with_seeds(3);
    SeedTool t{1, 7.0};
    plant_seed(s, t, {5, 5, 5}, false);
    EXPECT_EQ(s.matte.seeds.size(), 3u);
    EXPECT_EQ(s.matte.seeds[1].position, glm::dvec3(5, 5, 5));
    EXPECT_EQ(t.selected, 1);
    t.selected = -1;  // none selected: the first seed moves, and is selected
    plant_seed(s, t, {6, 6, 6}, false);
    EXPECT_EQ(s.matte.seeds[0].position, glm::dvec3(6, 6, 6));
    EXPECT_EQ(t.selected, 0);
    plant_seed(s, t, {7, 7, 7}, true);
    EXPECT_EQ(s.matte.seeds.size(), 4u);
    EXPECT_EQ(t.selected, 3);
    Scene empty = scene_with_seeds(0);
    SeedTool e;
    plant_seed(empty, e, {1, 1, 1}, false);
    EXPECT_EQ(empty.matte.seeds.size(), 1u);
    EXPECT_EQ(e.selected, 0);
}

TEST(SeedEdits, MovingASeedSelectsIt) {
    Scene s = scene_with_seeds(3);
    SeedTool t{0, 5.0};
    EXPECT_TRUE(move_seed(s, t, 2, {2, 4, 0}));
    EXPECT_EQ(t.selected, 2);
    EXPECT_FALSE(move_seed(s, t, 3, {0, 0, 0}));
    EXPECT_EQ(t.selected, 2);
}

TEST(SeedEdits, DeletingAnotherSeedKeepsTheSelectedOne) {
    Scene s = scene_with_seeds(4);
    SeedTool t{2, 5.0};
    ASSERT_TRUE(delete_seed(s, t, 0));
    EXPECT_EQ(selected_x(s, t), 2.0) << "the same seed stays selected, one place earlier";
    ASSERT_TRUE(delete_seed(s, t, 2));  // the seed at x = 3, after the selected one
    EXPECT_EQ(selected_x(s, t), 2.0);
}

TEST(SeedEdits, DeletingTheSelectedSeedSelectsItsSuccessorElseTheLastElseNone) {
    Scene s = scene_with_seeds(3);
    SeedTool t{1, 5.0};
    ASSERT_TRUE(delete_seed(s, t, 1));
    EXPECT_EQ(selected_x(s, t), 2.0) << "the seed that took its place";
    ASSERT_TRUE(delete_seed(s, t, 1));
    EXPECT_EQ(selected_x(s, t), 0.0) << "no successor: the one before it";
    ASSERT_TRUE(delete_seed(s, t, 0));
    EXPECT_EQ(t.selected, -1);
    EXPECT_FALSE(delete_seed(s, t, 0));
}

TEST(SeedEdits, DeletingWithNothingSelectedSelectsNothing) {
    Scene s = scene_with_seeds(2);
    SeedTool t{-1, 5.0};
    ASSERT_TRUE(delete_seed(s, t, 1));
    EXPECT_EQ(t.selected, -1);
    EXPECT_FALSE(delete_seed(s, t, -1));
}

TEST(SeedEdits, SelectingOutOfRangeSelectsNone) {
    Scene s = scene_with_seeds(2);
    SeedTool t;
    select_seed(s, t, 1);
    EXPECT_EQ(t.selected, 1);
    select_seed(s, t, 2);
    EXPECT_EQ(t.selected, -1);
    t.selected = 5;  // a stale index from a scene with more seeds
    EXPECT_EQ(selected_seed(s, t), nullptr);
}

TEST(SeedEdits, TheRadiusAppliesToTheSelectedSeedAndToNewOnes) {
    Scene s = scene_with_seeds(2);
    SeedTool t{1, 5.0};
    set_radius(s, t, 12.0);
    EXPECT_EQ(s.matte.seeds[1].radius, 12.0);
    EXPECT_EQ(s.matte.seeds[0].radius, 5.0);
    t.selected = -1;
    set_radius(s, t, kInf);
    EXPECT_EQ(s.matte.seeds[1].radius, 12.0);
    add_seed(s, t, {0, 0, 0});
    EXPECT_TRUE(std::isinf(s.matte.seeds[2].radius));
}

TEST(SeedEdits, ANewScenesToolSelectsItsFirstSeedAndTakesItsRadius) {
    Scene s = scene_with_seeds(2);
    s.matte.seeds[0].radius = 9.0;
    SeedTool t = seed_tool_for(s, *small_head());
    EXPECT_EQ(t.selected, 0);
    EXPECT_EQ(t.new_radius, 9.0);
    s.matte.seeds.clear();
    t = seed_tool_for(s, *small_head());
    EXPECT_EQ(t.selected, -1);
    EXPECT_NEAR(t.new_radius, 0.1 * glm::length(small_head()->world_extent()), 1e-9);
}

TEST(SeedNumbers, SeedsKeepTheirNumbersAndNewOnesNeverReuseOne) {
    Scene s = scene_with_seeds(3);
    SeedTool t = seed_tool_for(s, *small_head());
    EXPECT_EQ(seed_numbers(s, t), (std::vector<int>{1, 2, 3}));
    ASSERT_TRUE(delete_seed(s, t, 0));
    EXPECT_EQ(seed_numbers(s, t), (std::vector<int>{2, 3})) << "seed 2 stays seed 2";
    EXPECT_EQ(seed_number(s, t, 0), 2);
    ASSERT_TRUE(delete_seed(s, t, 1));  // seed 3, the highest
    add_seed(s, t, {7, 7, 7});
    EXPECT_EQ(seed_numbers(s, t), (std::vector<int>{2, 4})) << "3 was given before, to a seed now deleted";
}

TEST(SeedNumbers, NumbersFromAFileOrAnUndoStepAreTakenOnlyWhenTheyFit) {
    Scene s = scene_with_seeds(2);
    SeedTool t = seed_tool_for(s, *small_head());
    set_seed_numbers(s, t, {5, 9});
    EXPECT_EQ(seed_numbers(s, t), (std::vector<int>{5, 9}));
    add_seed(s, t, {1, 1, 1});
    EXPECT_EQ(seed_number(s, t, 2), 10);
    set_seed_numbers(s, t, {1, 2, 3});  // an undo step back: the counter stays above 10
    add_seed(s, t, {2, 2, 2});
    EXPECT_EQ(seed_number(s, t, 3), 11);
    for (const std::vector<int>& bad : {std::vector<int>{1, 1, 2, 3}, {0, 1, 2, 3}, {1, 2}}) {
        set_seed_numbers(s, t, bad);
        EXPECT_EQ(seed_numbers(s, t), (std::vector<int>{1, 2, 3, 4})) << "as many, positive and distinct, or 1, 2, ...";
    }
    s.matte.seeds.pop_back();  // an edit that bypassed the tool: the numbers no longer fit
    EXPECT_EQ(seed_number(s, t, 2), 3);
}

}  // namespace
}  // namespace vs::testing
