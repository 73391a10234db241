// The words the status line uses for an edit: seeds by their numbers, else the part of the scene.
#include <gtest/gtest.h>

#include "test_support.h"
#include "ui/session/change_words.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

TEST(ChangeWords, SeedsAreNamedByTheirNumbersNotTheirPlaces) {
    const Scene two = scene_with_seeds(2), three = scene_with_seeds(3);
    EXPECT_EQ(describe_change(two, {2, 3}, three, {2, 3, 4}), "planted seed 4");
    Scene without_first = two;
    without_first.matte.seeds.erase(without_first.matte.seeds.begin());
    EXPECT_EQ(describe_change(two, {2, 3}, without_first, {3}), "deleted seed 2");
    Scene moved = three;
    moved.matte.seeds[1].position.y = 5.0;
    EXPECT_EQ(describe_change(three, {1, 4, 6}, moved, {1, 4, 6}), "moved seed 4");
    moved.matte.seeds[2].position.y = 5.0;
    EXPECT_EQ(describe_change(three, {1, 4, 6}, moved, {1, 4, 6}), "moved seeds 4 and 6");
    Scene resized = three;
    resized.matte.seeds[0].radius = 9.0;
    EXPECT_EQ(describe_change(three, {1, 2, 3}, resized, {1, 2, 3}), "resized seed 1");
    EXPECT_TRUE(is_seed_move_or_delete("moved seeds 4 and 6"));
    EXPECT_TRUE(is_seed_move_or_delete("deleted seed 2"));
    EXPECT_FALSE(is_seed_move_or_delete("planted seed 4"));
}

TEST(ChangeWords, OtherEditsNameThePartOfTheScene) {
    const Scene s = scene_with_seeds(1);
    Scene camera = s;
    camera.camera.eye_dir = {1, 0, 0};
    EXPECT_EQ(describe_change(s, {1}, camera, {1}), "moved the camera");
    Scene cut = s;
    cut.cut.enabled = !cut.cut.enabled;
    EXPECT_EQ(describe_change(s, {1}, cut, {1}), "changed the cut-away");
    Scene maps = s;
    maps.opacity_map.interpolation = OpacityInterpolation::linear;
    EXPECT_EQ(describe_change(s, {1}, maps, {1}), "edited the opacity map");
    EXPECT_EQ(describe_change(s, {1}, s, {1}), "");
}

TEST(ChangeWords, WordsBegunAsASentence) {
    EXPECT_EQ(as_sentence("moved seed 3"), "Moved seed 3");
    EXPECT_EQ(as_sentence("Already"), "Already");
    EXPECT_EQ(as_sentence(""), "");
}

}  // namespace
}  // namespace vs::testing
