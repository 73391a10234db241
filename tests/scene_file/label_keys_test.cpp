// The labels section, a seed's label and the cut's label lists: round trip, overrides, bad
// values named by key, and loading the label map a scene names (core/scene_file/scene_labels.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/scene_file/scene_json.h"
#include "expect_scene_error.h"
#include "core/scene_file/scene_volume.h"
#include "label_nrrd_fixture.h"

namespace vs {
namespace {

using nlohmann::json;

Scene labelled_scene() {
    Scene s = default_scene();
    s.labels.path = "/data/aal.nii.gz";
    s.labels.table = "/data/aal.nii.txt";
    LabelItem hidden;
    hidden.value = 3;
    hidden.visible = false;
    LabelItem styled;
    styled.value = 40000;
    styled.name = "cortex, left";
    styled.colour = glm::dvec3(0.25, 0.5, 1.0);
    styled.opacity = 0.5;
    s.labels.items = {hidden, styled};
    s.labels.unlabelled = UnlabelledDisplay::hide;
    s.labels.colour_mode = LabelColourMode::tint;
    s.labels.slicer_style = SlicerLabelStyle::fill;
    s.labels.slicer_opacity = 0.25;
    Seed seed{{1, 2, 3}, 4.5};
    seed.label = 7;
    s.matte.seeds = {seed, Seed{{4, 5, 6}, 2}};
    s.cut.remove_labels = {1, 2};
    s.cut.keep_labels = {9};
    return s;
}

TEST(LabelKeys, RoundTripLosesNothing) {
    const Scene s = labelled_scene();
    const json j = scene_to_json(s);
    EXPECT_FALSE(j["labels"]["items"][0].contains("colour")) << "an item writes only what it overrides";
    EXPECT_FALSE(j["matte"]["seeds"][1].contains("label")) << "a seed for any label writes none";
    EXPECT_EQ(j["labels"]["slicer"]["style"], "fill");
    const Scene back = scene_from_json(j);
    EXPECT_EQ(scene_to_json(back), j);
    EXPECT_EQ(back.labels, s.labels);
    EXPECT_EQ(back.matte.seeds, s.matte.seeds);
    EXPECT_EQ(back.cut, s.cut);
    validate_scene(back);
}

TEST(LabelKeys, DefaultsDescribeNoLabels) {
    const Scene s = scene_from_json(json::object());
    EXPECT_TRUE(s.labels.path.empty());
    EXPECT_TRUE(s.labels.items.empty());
    EXPECT_EQ(s.labels.unlabelled, UnlabelledDisplay::show);
    EXPECT_EQ(s.labels.colour_mode, LabelColourMode::replace);
    EXPECT_EQ(s.labels.slicer_style, SlicerLabelStyle::outline);
    EXPECT_TRUE(s.cut.keep_labels.empty() && s.cut.remove_labels.empty());
}

TEST(LabelKeys, PathsAreRelativeToTheSceneFile) {
    const Scene s = scene_from_json(json::parse(R"({"labels": {"path": "seg/aal.nii.gz", "table": "aal.lut"}})"),
                                    "/data/scenes");
    EXPECT_EQ(s.labels.path, "/data/scenes/seg/aal.nii.gz");
    EXPECT_EQ(s.labels.table, "/data/scenes/aal.lut");
}

TEST(LabelKeys, OverridesSetTheLabelKeys) {
    json j = json::object();
    apply_override(j, "labels.colour_mode=off");
    apply_override(j, R"(labels.items=[{"value": 5, "opacity": 0.2}])");
    apply_override(j, "cut.keep_labels=[4, 5]");
    apply_override(j, R"(matte.seeds=[{"position": [1, 2, 3], "radius": 5, "label": 12}])");
    const Scene s = scene_from_json(j);
    EXPECT_EQ(s.labels.colour_mode, LabelColourMode::off);
    ASSERT_EQ(s.labels.items.size(), 1u);
    EXPECT_EQ(s.labels.items[0].value, 5);
    EXPECT_EQ(s.labels.items[0].opacity, 0.2);
    EXPECT_FALSE(s.labels.items[0].visible.has_value());
    EXPECT_EQ(s.cut.keep_labels, (std::vector<int>{4, 5}));
    EXPECT_EQ(s.matte.seeds[0].label, 12);
}

TEST(LabelKeys, EachBadValueNamesItsKey) {
    expect_error(R"({"labels": {"colour_mode": "paint"}})", "\"paint\" is not one of replace, tint, off");
    expect_error(R"({"labels": {"unlabelled": "maybe"}})", "\"maybe\" is not one of show, hide");
    expect_error(R"({"labels": {"slicer": {"style": "dots"}}})", "labels.slicer.style");
    expect_error(R"({"labels": {"slicer": {"opacity": 2}}})", "labels.slicer.opacity\": must be in [0, 1]");
    expect_error(R"({"labels": {"path": 3}})", "labels.path");
    expect_error(R"({"labels": {"colour": "red"}})", "unknown scene key \"labels.colour\"");
    expect_error(R"({"labels": {"items": {"value": 1}}})", "labels.items\": must be an array");
    expect_error(R"({"labels": {"items": [{"name": "x"}]}})", "labels.items[0]\": must be an object with a \"value\"");
    expect_error(R"({"labels": {"items": [{"value": 70000}]}})",
                 "labels.items[0].value\": must be a label value between 0 and 65535, got 70000");
    expect_error(R"({"labels": {"items": [{"value": 1.5}]}})", "labels.items[0].value\": must be an integer");
    expect_error(R"({"labels": {"items": [{"value": 1, "colour": [2, 0, 0]}]}})",
                 "labels.items[0].colour\": must be r, g, b in [0, 1]");
    expect_error(R"({"labels": {"items": [{"value": 1, "opacity": -0.5}]}})",
                 "labels.items[0].opacity\": must be in [0, 1], got -0.5");
    expect_error(R"({"labels": {"items": [{"value": 1, "visible": "yes"}]}})", "labels.items[0].visible");
    expect_error(R"({"labels": {"items": [{"value": 1, "hue": 3}]}})", "unknown scene key \"labels.items[0].hue\"");
    expect_error(R"({"labels": {"items": [{"value": 2}, {"value": 2}]}})", "label 2 is given twice (items 0 and 1)");
    expect_error(R"({"matte": {"seeds": [{"position": [1, 2, 3], "label": -1}]}})",
                 "matte.seeds[0].label\": must be a label value between 0 and 65535 (0: any), got -1");
    expect_error(R"({"matte": {"seeds": [{"position": [1, 2, 3], "label": "cortex"}]}})", "matte.seeds[0].label");
    expect_error(R"({"cut": {"keep_labels": [1, 70000]}})", "cut.keep_labels\": must be between 0 and 65535, got 70000");
    expect_error(R"({"cut": {"remove_labels": 3}})", "cut.remove_labels\": must be an array of integers");
    expect_error(R"({"cut": {"remove_labels": [3], "keep_labels": [3]}})", "label 3 is also in cut.remove_labels");
}

std::filesystem::path temp_folder() { return testing::own_temp_folder("vseeds_label_keys"); }

TEST(LabelKeys, LoadingASceneLoadsItsLabelsWithTableAndStatistics) {
    const auto dir = temp_folder();
    Scene s = testing::halves_scan_scene();
    s.labels.path = testing::write_halves_label_nrrd(dir / "halves.nrrd", glm::dvec3(0));
    std::ofstream(dir / "halves.txt") << "1 1 0 0 1 1 1 \"lower\"\n2 0 0 1 1 1 1 \"upper\"\n";  // ITK-SNAP
    s.labels.table = (dir / "halves.txt").string();
    const LoadedScene loaded = load_scene(s);
    ASSERT_TRUE(loaded.labels);
    EXPECT_TRUE(loaded.labels->loaded_for(s.labels));
    EXPECT_EQ(loaded.labels->map.present(), (std::vector<std::uint16_t>{1, 2}));
    ASSERT_NE(loaded.labels->table.find(2), nullptr);
    EXPECT_EQ(loaded.labels->table.find(2)->name, "upper");
    const LabelStatistics* upper = loaded.labels->statistics_of(2);
    ASSERT_NE(upper, nullptr);
    EXPECT_EQ(upper->voxels, 32u);  // two of the four slices
    EXPECT_DOUBLE_EQ(upper->mean, 5.0);
    EXPECT_EQ(loaded.labels->statistics_of(3), nullptr);

    s.labels.path.clear();
    EXPECT_FALSE(load_scene(s).labels) << "no labels.path: no label map";
}

TEST(LabelKeys, ALabelFileThatCannotServeTheScanIsNamedByItsKey) {
    const auto dir = temp_folder();
    Scene s = testing::halves_scan_scene();
    const VolumePtr scan = load_scene_volume(s);
    auto message = [&](const Scene& scene) {
        try {
            load_scene_labels(scene, *scan);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    s.labels.path = testing::write_halves_label_nrrd(dir / "far.nrrd", glm::dvec3(1000, 1000, 1000));
    EXPECT_NE(message(s).find("scene key \"labels.path\""), std::string::npos) << message(s);
    EXPECT_NE(message(s).find("does not overlap the scan"), std::string::npos) << message(s);
    s.labels.path = (dir / "absent.nrrd").string();
    EXPECT_NE(message(s).find("scene key \"labels.path\""), std::string::npos) << message(s);
    s.labels.path = testing::write_halves_label_nrrd(dir / "near.nrrd", glm::dvec3(0));
    std::ofstream(dir / "broken.txt") << "1 1 0 0 1 1 1 \"unclosed\n";
    s.labels.table = (dir / "broken.txt").string();
    EXPECT_NE(message(s).find("scene key \"labels.table\""), std::string::npos) << message(s);
    EXPECT_NE(message(s).find("broken.txt: line 1"), std::string::npos) << message(s);
}

TEST(LabelKeys, AnAtlasFindsMricronTablesBesideIt) {
    const auto dir = temp_folder();
    std::ofstream(dir / "atlas.nii.txt") << "1 Precentral_L 2001\n";
    EXPECT_EQ(companion_label_table((dir / "atlas.nii.gz").string()), (dir / "atlas.nii.txt").string());
    EXPECT_EQ(companion_label_table((dir / "other.nii.gz").string()), "");
    EXPECT_EQ(companion_label_table("/x/brain.seg.nrrd"), "/x/brain.seg.nrrd");
}

}  // namespace
}  // namespace vs
