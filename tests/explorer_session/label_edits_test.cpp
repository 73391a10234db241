// The explorer's label edits without a window: overrides kept minimal in labels.items, show only
// and show all, a new label map, undo and redo of each, sessions that keep them, the background
// label load, and the slicer's label layer.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/labels/label_lookup.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/view/label_slice.h"
#include "label_nrrd_fixture.h"
#include "ui/session/label_edits.h"
#include "ui/session/label_load_job.h"
#include "ui/session/label_overlay.h"
#include "ui/session/label_sync.h"
#include "ui/session/undo_history.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

LabelTable three_regions() {
    return LabelTable({{1, "grey", {0.5f, 0.5f, 0.5f}, 1.0f, true},
                       {2, "white", {1.0f, 1.0f, 1.0f}, 1.0f, true},
                       {3, "csf", {0.0f, 0.0f, 1.0f}, 0.5f, false}});
}

TEST(LabelEdits, AnOverrideHoldsOnlyWhatDiffersFromTheTable) {
    Scene s;
    const LabelTable table = three_regions();
    EXPECT_TRUE(set_label_visible(s, table, 2, false));
    ASSERT_EQ(s.labels.items.size(), 1u);
    EXPECT_EQ(s.labels.items[0].value, 2);
    EXPECT_EQ(s.labels.items[0].visible, false);
    EXPECT_FALSE(s.labels.items[0].colour.has_value());
    EXPECT_FALSE(set_label_visible(s, table, 2, false)) << "the same value again changes nothing";
    EXPECT_TRUE(set_label_opacity(s, table, 1, 0.25));
    EXPECT_TRUE(set_label_colour(s, table, 1, {1.0, 0.0, 0.0}));
    ASSERT_EQ(s.labels.items.size(), 2u);
    EXPECT_EQ(s.labels.items[0].value, 1) << "items stay in ascending value";
    EXPECT_EQ(s.labels.items[0].opacity, 0.25);
    // Back to the table's look: the fields go, then the item.
    EXPECT_TRUE(set_label_visible(s, table, 2, true));
    EXPECT_EQ(s.labels.items.size(), 1u);
    EXPECT_TRUE(set_label_opacity(s, table, 1, 1.0));
    EXPECT_TRUE(set_label_colour(s, table, 1, {0.5, 0.5, 0.5}));
    EXPECT_TRUE(s.labels.items.empty());
    validate_scene(s);
}

TEST(LabelEdits, ShowOnlyThenShowAll) {
    Scene s;
    const LabelTable table = three_regions();
    EXPECT_TRUE(show_only_label(s, table, 3));
    const LabelLookup only = resolve_label_lookup(s.labels, table);
    EXPECT_FALSE(only.look(1).visible);
    EXPECT_FALSE(only.look(2).visible);
    EXPECT_TRUE(only.look(3).visible) << "the table hid it; show only shows it";
    EXPECT_EQ(only.look(3).opacity, 0.5f);
    EXPECT_FALSE(only.look(0).visible) << "the structure alone: the unlabelled voxels go too";
    EXPECT_TRUE(show_all_labels(s, table));
    const LabelLookup all = resolve_label_lookup(s.labels, table);
    for (std::uint16_t v = 0; v <= 3; ++v) EXPECT_TRUE(all.look(v).visible) << v;
    ASSERT_EQ(s.labels.items.size(), 1u) << "only the table's hidden label needs an override";
    EXPECT_EQ(s.labels.items[0].value, 3);
}

TEST(LabelEdits, ANewLabelMapDropsTheOldOnesOverridesAndRestrictions) {
    Scene s;
    s.labels.path = "/a/old.nii.gz";
    s.labels.table = "/a/old.txt";
    set_label_visible(s, three_regions(), 1, false);
    s.matte.seeds = {Seed{{1, 2, 3}, 4}};
    s.matte.seeds[0].label = 2;
    s.cut.keep_labels = {3};
    s.labels.slicer_style = SlicerLabelStyle::fill;
    EXPECT_TRUE(set_label_map(s, "/a/new.nrrd"));
    EXPECT_EQ(s.labels.path, "/a/new.nrrd");
    EXPECT_TRUE(s.labels.table.empty() && s.labels.items.empty() && s.cut.keep_labels.empty());
    EXPECT_EQ(s.matte.seeds[0].label, 0);
    EXPECT_EQ(s.labels.slicer_style, SlicerLabelStyle::fill) << "display choices stay";
    EXPECT_FALSE(set_label_map(s, "/a/new.nrrd"));
}

TEST(LabelEdits, ASeedAndTheCutAreRestrictedToLabels) {
    Scene s;
    s.matte.seeds = {Seed{{1, 2, 3}, 4}, Seed{{5, 6, 7}, 2}};
    EXPECT_TRUE(set_seed_label(s, 1, 12, true));
    EXPECT_EQ(s.matte.seeds[1].label, 12);
    EXPECT_EQ(s.matte.seeds[0].label, 0);
    EXPECT_FALSE(set_seed_label(s, 1, 7, false)) << "clearing another label leaves this one";
    EXPECT_TRUE(set_seed_label(s, 1, 12, false));
    EXPECT_EQ(s.matte.seeds[1].label, 0);
    EXPECT_FALSE(set_seed_label(s, 5, 12, true)) << "no seed 5";

    EXPECT_TRUE(set_cut_removes_label(s, 9, true));
    EXPECT_TRUE(set_cut_removes_label(s, 3, true));
    EXPECT_EQ(s.cut.remove_labels, (std::vector<int>{3, 9}));
    EXPECT_TRUE(set_cut_keeps_label(s, 3, true)) << "kept: no longer cut-only";
    EXPECT_EQ(s.cut.keep_labels, (std::vector<int>{3}));
    EXPECT_EQ(s.cut.remove_labels, (std::vector<int>{9}));
    EXPECT_FALSE(set_cut_keeps_label(s, 3, true));
    validate_scene(s);
    EXPECT_TRUE(set_cut_keeps_label(s, 3, false));
    EXPECT_TRUE(s.cut.keep_labels.empty());
}

SceneSnapshot snapshot_of(const Scene& s) { return {std::make_shared<const Scene>(s)}; }

TEST(LabelEdits, EachEditIsUndoneAndRedoneAndSavedWithTheSession) {
    Scene s;
    s.labels.path = "/a/map.nrrd";
    const LabelTable table = three_regions();
    UndoHistory history;
    history.reset(snapshot_of(s));
    ASSERT_TRUE(set_label_colour(s, table, 2, {0.0, 1.0, 0.0}));
    ASSERT_TRUE(history.commit(snapshot_of(s)));
    ASSERT_TRUE(show_only_label(s, table, 2));
    ASSERT_TRUE(history.commit(snapshot_of(s)));
    const Scene edited = s;

    const auto before_only = history.undo();
    ASSERT_TRUE(before_only);
    EXPECT_TRUE(resolve_label_lookup(before_only->scene->labels, table).look(1).visible);
    EXPECT_EQ(resolve_label_lookup(before_only->scene->labels, table).look(2).colour, glm::vec3(0.0f, 1.0f, 0.0f));
    const auto first = history.undo();
    ASSERT_TRUE(first);
    EXPECT_TRUE(first->scene->labels.items.empty());
    EXPECT_EQ(history.redo()->scene->labels, before_only->scene->labels);
    EXPECT_EQ(history.redo()->scene->labels, edited.labels);

    const auto file = own_temp_folder("vseeds_label_session") / "session.vseeds.json";
    save_scene_file(edited, file.string());
    const Scene reopened = load_scene_file(file.string());
    EXPECT_EQ(reopened.labels, edited.labels);
}

LabelLoadJob& wait(LabelLoadJob& job) {
    while (!job.done()) std::this_thread::yield();
    return job;
}

TEST(LabelLoadJob, LoadsOntoTheScanOrSaysWhyNot) {
    const auto dir = own_temp_folder("vseeds_label_job");
    const VolumePtr scan = load_scene_volume(halves_scan_scene());
    LabelSettings settings;
    settings.path = write_halves_label_nrrd(dir / "halves.nrrd");
    LabelLoadJob good(settings, scan);
    ASSERT_TRUE(wait(good).result()) << good.error();
    EXPECT_EQ(good.result()->scan, scan->id());
    EXPECT_TRUE(good.result()->loaded_for(settings));
    EXPECT_EQ(good.result()->statistics_of(1)->voxels, 32u);
    EXPECT_EQ(good.result()->table.find(2)->name, "label 2") << "no table: generated names";

    settings.path = write_halves_label_nrrd(dir / "far.nrrd", glm::dvec3(-500, 0, 0));
    LabelLoadJob far(settings, scan);
    EXPECT_FALSE(wait(far).result());
    EXPECT_NE(far.error().find("scene key \"labels.path\""), std::string::npos) << far.error();
    EXPECT_NE(far.error().find("does not overlap"), std::string::npos) << far.error();
}

// Syncs until the background load is over, as the explorer's frames do.
void settle(LabelSync& sync, EditedScene& st, Message& message) {
    sync.sync(st, message);
    while (sync.loading()) {
        std::this_thread::yield();
        sync.sync(st, message);
    }
}

TEST(LabelSync, TheLoadedMapFollowsTheScenesLabelsPathAndVolume) {
    const auto dir = own_temp_folder("vseeds_label_sync");
    EditedScene st;
    st.scene = halves_scan_scene();
    st.volume = load_scene_volume(st.scene);
    const std::string halves = write_halves_label_nrrd(dir / "halves.nrrd");
    const std::string far = write_halves_label_nrrd(dir / "far.nrrd", glm::dvec3(-500, 0, 0));
    LabelSync sync;
    Message message;
    settle(sync, st, message);
    EXPECT_FALSE(st.labels) << "no labels.path, no map";

    set_label_map(st.scene, halves);  // File > Open label map...
    settle(sync, st, message);
    ASSERT_TRUE(st.labels);
    EXPECT_NE(message.text.find("Label map halves.nrrd: 2 labels."), std::string::npos) << message.text;
    const SceneLabelsPtr first = st.labels;
    sync.sync(st, message);
    EXPECT_EQ(st.labels, first) << "nothing to load again";
    EXPECT_FALSE(sync.loading());

    set_label_map(st.scene, far);
    settle(sync, st, message);
    EXPECT_FALSE(st.labels);
    EXPECT_TRUE(message.error);
    EXPECT_NE(message.text.find("does not overlap"), std::string::npos) << message.text;
    message = {};
    sync.sync(st, message);
    EXPECT_FALSE(sync.loading()) << "a map that failed is not tried again every frame";
    EXPECT_TRUE(message.text.empty());

    st.scene.labels.path = halves;  // an undo back to the map that loaded
    settle(sync, st, message);
    ASSERT_TRUE(st.labels);
    st.volume = load_scene_volume(st.scene);  // the volume read again (another frame, a new geometry)
    settle(sync, st, message);
    ASSERT_TRUE(st.labels);
    EXPECT_NE(st.labels, first) << "loaded again onto the new scan";
    EXPECT_EQ(st.labels->scan, st.volume->id());

    st.scene.labels.path.clear();  // Close map
    sync.sync(st, message);
    EXPECT_FALSE(st.labels);
}

// A 5 x 5 image holding a 3 x 3 square of label 7 in its middle.
std::vector<std::uint16_t> square() {
    std::vector<std::uint16_t> labels(25, 0);
    for (int y = 1; y <= 3; ++y)
        for (int x = 1; x <= 3; ++x) labels[std::size_t(y * 5 + x)] = 7;
    return labels;
}

int drawn(const std::vector<std::uint32_t>& pixels) {
    return int(std::count_if(pixels.begin(), pixels.end(), [](std::uint32_t p) { return p >> 24 != 0; }));
}

TEST(LabelOverlay, OutlinesFillsAndTheSelectedLabel) {
    LabelSettings settings;
    LabelItem red;
    red.value = 7;
    red.colour = glm::dvec3(1.0, 0.0, 0.0);
    settings.items = {red};
    const LabelLookup lookup = resolve_label_lookup(settings, LabelTable{});
    const auto outline = label_overlay_pixels(square(), 5, 5, lookup, SlicerLabelStyle::outline, 0.6, -1);
    EXPECT_EQ(drawn(outline), 8) << "the square's ring, not its centre";
    EXPECT_EQ(outline[2 * 5 + 2], 0u);
    EXPECT_EQ(outline[1 * 5 + 1], 0x000000FFu | (std::uint32_t(153) << 24)) << "red at 0.6 opacity";
    const auto fill = label_overlay_pixels(square(), 5, 5, lookup, SlicerLabelStyle::fill, 0.6, -1);
    EXPECT_EQ(drawn(fill), 9);
    const auto chosen = label_overlay_pixels(square(), 5, 5, lookup, SlicerLabelStyle::outline, 0.6, 7);
    EXPECT_EQ(drawn(chosen), 9) << "the selected label is filled too";
    EXPECT_EQ(chosen[1 * 5 + 1] >> 24, 255u) << "and its outline opaque";
    EXPECT_EQ(chosen[2 * 5 + 2] >> 24, 153u);
    EXPECT_EQ(drawn(label_overlay_pixels(square(), 5, 5, lookup, SlicerLabelStyle::off, 0.6, 7)), 0);

    settings.items[0].visible = false;
    const LabelLookup hidden = resolve_label_lookup(settings, LabelTable{});
    EXPECT_EQ(drawn(label_overlay_pixels(square(), 5, 5, hidden, SlicerLabelStyle::fill, 0.6, -1)), 0);
}

TEST(LabelOverlay, TheSliceShowsTheLabelOfTheNearestVoxel) {
    const auto dir = own_temp_folder("vseeds_label_slice");
    Scene scene = halves_scan_scene();
    scene.labels.path = write_halves_label_nrrd(dir / "halves.nrrd");
    const LoadedScene loaded = load_scene(scene);
    ASSERT_TRUE(loaded.labels);
    // A coronal plane through the middle of the 4^3 grid (voxel centres 0..3 mm): z up the image.
    SlicePlane plane;
    plane.centre = {1.5, 1.5, 1.5};
    plane.normal = {0, 1, 0};
    plane.u = {1, 0, 0};
    plane.v = {0, 0, 1};
    plane.height = 8.0;  // 8 mm over 8 pixels: 1 mm a pixel, the grid in the middle 4 x 4
    const std::vector<std::uint16_t> labels = sample_label_slice(*loaded.volume, loaded.labels->map, plane, 8, 8);
    // Pixel row y is at z = 1.5 + (4 - (y + 0.5)); rows 2..3 reach z = 3, 2 (label 2), rows 4..5 z = 1, 0.
    EXPECT_EQ(labels[2 * 8 + 3], 2);
    EXPECT_EQ(labels[3 * 8 + 3], 2);
    EXPECT_EQ(labels[4 * 8 + 3], 1);
    EXPECT_EQ(labels[5 * 8 + 3], 1);
    EXPECT_EQ(labels[0 * 8 + 3], 0) << "above the grid";
    EXPECT_EQ(labels[3 * 8 + 0], 0) << "left of the grid";
    EXPECT_EQ(label_probe_text(loaded.labels.get(), loaded.labels->table, *loaded.volume, {1, 1, 3}), "label 2 label 2");
    EXPECT_EQ(label_probe_text(loaded.labels.get(), loaded.labels->table, *loaded.volume, {1, 1, 30}), "");
}

}  // namespace
}  // namespace vs::testing
