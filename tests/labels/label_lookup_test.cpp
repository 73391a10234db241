// The resolved label lookup: a scene's items laid over the table, label 0 as labels.unlabelled
// says, hidden labels at opacity 0, and values no entry names in their generated colours.
#include <gtest/gtest.h>

#include "core/labels/label_lookup.h"

namespace vs {
namespace {

LabelTable two_regions() {
    return LabelTable({{1, "grey", {0.5f, 0.5f, 0.5f}, 1.0f, true}, {4, "white", {1.0f, 1.0f, 1.0f}, 0.8f, true}});
}

TEST(LabelLookup, TheTableAloneGivesEachLabelItsEntry) {
    LabelSettings settings;
    const LabelLookup lookup = resolve_label_lookup(settings, two_regions());
    ASSERT_EQ(lookup.looks().size(), 5u);  // values 0..4
    EXPECT_EQ(lookup.colour_mode(), LabelColourMode::replace);
    EXPECT_EQ(lookup.look(1), (LabelLook{{0.5f, 0.5f, 0.5f}, 1.0f, true}));
    EXPECT_EQ(lookup.look(4), (LabelLook{{1.0f, 1.0f, 1.0f}, 0.8f, true}));
    // Unnamed values between entries and values beyond the table: generated colour, opaque.
    EXPECT_EQ(lookup.look(2), (LabelLook{generated_label_colour(2), 1.0f, true}));
    EXPECT_EQ(lookup.look(900), (LabelLook{generated_label_colour(900), 1.0f, true}));
    EXPECT_EQ(lookup.look(0), (LabelLook{glm::vec3(1.0f), 1.0f, true})) << "the background shows by default";
}

TEST(LabelLookup, ItemsOverrideOnlyWhatTheySay) {
    LabelSettings settings;
    LabelItem dim;
    dim.value = 4;
    dim.opacity = 0.25;
    LabelItem hidden;
    hidden.value = 1;
    hidden.visible = false;
    LabelItem added;
    added.value = 7;
    added.colour = glm::dvec3(0.0, 1.0, 0.0);
    settings.items = {dim, hidden, added};
    settings.unlabelled = UnlabelledDisplay::hide;
    settings.colour_mode = LabelColourMode::tint;
    const LabelLookup lookup = resolve_label_lookup(settings, two_regions());
    EXPECT_EQ(lookup.colour_mode(), LabelColourMode::tint);
    EXPECT_EQ(lookup.look(4), (LabelLook{{1.0f, 1.0f, 1.0f}, 0.25f, true})) << "colour kept, opacity replaced";
    EXPECT_EQ(lookup.look(1), (LabelLook{{0.5f, 0.5f, 0.5f}, 0.0f, false})) << "a hidden label scales opacity to 0";
    ASSERT_EQ(lookup.looks().size(), 8u) << "an item beyond the table extends the lookup";
    EXPECT_EQ(lookup.look(7), (LabelLook{{0.0f, 1.0f, 0.0f}, 1.0f, true}));
    EXPECT_EQ(lookup.look(0), (LabelLook{glm::vec3(1.0f), 0.0f, false})) << "unlabelled: hide";

    const LabelTable applied = apply_label_items(two_regions(), settings);
    ASSERT_NE(applied.find(7), nullptr);
    EXPECT_EQ(applied.find(7)->name, "label 7");
    EXPECT_EQ(applied.find(4)->name, "white");
    EXPECT_FALSE(applied.find(1)->visible);
}

TEST(LabelLookup, ALabelNamedBackgroundStillFollowsUnlabelled) {
    // ITK-SNAP tables name label 0 "Clear Label"; its colour never paints the background.
    LabelSettings settings;
    const LabelLookup lookup =
        resolve_label_lookup(settings, LabelTable({{0, "Clear Label", {0.0f, 0.0f, 0.0f}, 0.0f, false}}));
    EXPECT_EQ(lookup.look(0), (LabelLook{glm::vec3(1.0f), 1.0f, true}));
}

TEST(LabelLookup, NoLabelsShowEverythingUncoloured) {
    const LabelLookup none;
    EXPECT_EQ(none.colour_mode(), LabelColourMode::off);
    EXPECT_TRUE(none.look(0).visible);
    EXPECT_EQ(resolve_label_lookup(LabelSettings{}, LabelTable{}).looks().size(), 1u);
}

}  // namespace
}  // namespace vs
