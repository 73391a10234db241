// The Labels pane and the slicer's label layer under Xvfb, on Debian's mricron-data (the AAL
// atlas over the Colin27 template): the map loads with its MRIcron table, fills show each
// region's colour on the slice, hiding, show only and show all are scene edits that Ctrl+Z
// undoes, Ctrl+click in the slicer selects the label under the pointer, and File > Open label
// map... opens one over a scan.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/image_io.h"
#include "core/view/label_slice.h"

#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;
using namespace replay;

const std::string kTemplates = "/usr/share/mricron/templates";

// A scene of ch2 with the AAL atlas, its labels filled opaquely in the slicer, so a pixel of a
// region shows exactly the region's colour.
std::string write_atlas_scene(const std::string& dir, bool with_labels = true) {
    const std::string path = dir + "/atlas.vseeds.json";
    json scene = {{"format", "vseeds-scene"},
                  {"version", 1},
                  {"volume", {{"path", kTemplates + "/ch2.nii.gz"}}},
                  {"labels", {{"path", kTemplates + "/aal.nii.gz"}, {"slicer", {{"style", "fill"}, {"opacity", 1.0}}}}},
                  {"image", {{"width", 96}, {"height", 96}}}};
    if (!with_labels) scene.erase("labels");
    std::ofstream(path) << scene.dump(1);
    return path;
}

struct SlicerPick {
    std::array<float, 2> at{};  // window point
    std::uint16_t label = 0;
    glm::vec3 colour{0.0f};
};

// A window point of the slicer well inside one region (its 7 x 7 pixel neighbourhood all that
// label, and not label 1, whose row the test hides), found from the slice the state dump's plane
// shows, as sample_label_slice makes it.
std::optional<SlicerPick> pick_region(const json& state, const LoadedScene& atlas) {
    const std::array<float, 4> r = rect_of(state, "slicer");
    const int w = int(r[2] - r[0]), h = int(r[3] - r[1]);
    auto vec = [](const json& j) { return glm::dvec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); };
    const json& s = state["slice"];
    SlicePlane plane;
    plane.centre = vec(s["centre"]);
    plane.normal = vec(s["normal"]);
    plane.u = vec(s["u"]);
    plane.v = vec(s["v"]);
    plane.height = s["height"].get<double>();
    const std::vector<std::uint16_t> labels = sample_label_slice(*atlas.volume, atlas.labels->map, plane, w, h);
    for (int y = h / 3; y < h - 4; ++y)
        for (int x = w / 3; x < w - 4; ++x) {
            const std::uint16_t v = labels[std::size_t(y) * w + x];
            if (v <= 1) continue;
            bool uniform = true;
            for (int dy = -3; dy <= 3 && uniform; ++dy)
                for (int dx = -3; dx <= 3 && uniform; ++dx) uniform = labels[std::size_t(y + dy) * w + x + dx] == v;
            if (uniform) return SlicerPick{{r[0] + x + 0.5f, r[1] + y + 0.5f}, v, atlas.labels->table.find(v)->colour};
        }
    return std::nullopt;
}

glm::vec3 pixel(const Image& image, std::array<float, 2> at) {
    return image.pixels[std::size_t(at[1]) * std::size_t(image.width) + std::size_t(at[0])];
}

// Why the tests cannot run here, or empty.
std::string missing_data() {
    for (const char* name : {"ch2.nii.gz", "aal.nii.gz", "aal.nii.lut"})
        if (!std::filesystem::exists(kTemplates + "/" + name))
            return kTemplates + "/" + name + " is absent: install Debian's mricron-data (scripts/debian-packages.txt lists it)";
    return "";
}

TEST(ExplorerLabels, AnAtlasShowsInTheSlicerAndItsLabelsAreEditedUndoablyAndPickedByCtrlClick) {
    if (const std::string why = missing_data(); !why.empty()) GTEST_SKIP() << why;
    const std::string dir = test_folder("labels_atlas");
    const std::string scene = write_atlas_scene(dir);
    const ExplorerRun layout = run_explorer(dir, {scene, "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    ASSERT_EQ(layout.state["labels"]["loaded"], 116) << layout.state["labels"];
    const std::string opened = layout.state["message"]["text"].get<std::string>();
    EXPECT_NE(opened.find("Label map aal.nii.gz: 116 labels"), std::string::npos) << opened;
    for (const char* rect : {"label_visible_1", "label_only_1", "labels_show_all", "labels_filter"})
        ASSERT_TRUE(layout.state["rects"].contains(rect)) << rect << " was not drawn";

    const LoadedScene atlas = load_scene(load_scene_file(scene));
    ASSERT_TRUE(atlas.labels);
    const std::optional<SlicerPick> pick = pick_region(layout.state, atlas);
    ASSERT_TRUE(pick) << "no region of the atlas fills a 7 x 7 patch of the slice";
    const Image filled = read_image(dir + "/layout.png");
    const glm::vec3 shown = pixel(filled, pick->at);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(shown[c], pick->colour[c], 2.5 / 255.0) << "label " << pick->label << " is filled in its colour";

    json events = {{{"type", "wait_idle"}}};
    for (const json& e : click_on(layout.state, "label_visible_1")) events.push_back(e);
    settle_and_shoot(events, dir, "hidden");
    events.push_back(key("Z", true));
    settle_and_shoot(events, dir, "undone");
    for (const json& e : click_on(layout.state, "label_only_1")) events.push_back(e);
    settle_and_shoot(events, dir, "only");
    for (const json& e : click_on(layout.state, "labels_show_all")) events.push_back(e);
    settle_and_shoot(events, dir, "all");
    click(events, pick->at, {{"ctrl", true}});
    settle_and_shoot(events, dir, "selected");
    const ExplorerRun r = run_explorer(dir, {scene}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;

    const json hidden = read_json(dir + "/hidden.json");
    EXPECT_EQ(hidden["scene"]["labels"]["items"], json::parse(R"([{"value": 1, "visible": false}])"));
    EXPECT_TRUE(read_json(dir + "/undone.json")["scene"]["labels"]["items"].empty()) << "Ctrl+Z shows it again";
    const json only = read_json(dir + "/only.json");
    EXPECT_EQ(only["scene"]["labels"]["items"].size(), 115u) << "every other label hidden";
    const Image only_image = read_image(dir + "/only.png");
    EXPECT_GT(glm::length(pixel(only_image, pick->at) - pick->colour), 0.05f) << "label " << pick->label << " is hidden";
    EXPECT_TRUE(read_json(dir + "/all.json")["scene"]["labels"]["items"].empty());
    const json selected = read_json(dir + "/selected.json");
    EXPECT_EQ(selected["labels"]["selected"], pick->label);
    const std::string said = selected["message"]["text"].get<std::string>();
    EXPECT_NE(said.find("Selected label " + std::to_string(pick->label) + " " + atlas.labels->table.find(pick->label)->name),
              std::string::npos)
        << said;
    EXPECT_EQ(selected["scene"]["matte"]["seeds"].size(), 0u) << "Ctrl+click plants no seed";
}

// The File menu's Open label map... browses the scan's folder; choosing the atlas there sets
// labels.path, loads it in the background and shows the Labels pane; Ctrl+Z closes it again.
TEST(ExplorerLabels, FileOpenLabelMapOpensTheAtlasOverTheScan) {
    if (const std::string why = missing_data(); !why.empty()) GTEST_SKIP() << why;
    const std::string dir = test_folder("labels_open");
    const std::string scene = write_atlas_scene(dir, false);
    json menu = {{{"type", "wait_idle"}}};
    const ExplorerRun plain = run_explorer(dir, {scene, "--screenshot", dir + "/plain.png"});
    ASSERT_EQ(plain.exit_code, 0) << plain.log;
    EXPECT_TRUE(plain.state["labels"]["loaded"].is_null());
    EXPECT_FALSE(plain.state["rects"].contains("labels_filter")) << "no label map, no Labels pane";
    for (const json& e : click_on(plain.state, "menu_file")) menu.push_back(e);
    menu.push_back({{"type", "wait"}, {"frames", 3}});
    const ExplorerRun with_menu = run_explorer(dir, {scene}, menu);
    ASSERT_TRUE(with_menu.state["rects"].contains("menu_open_labels")) << with_menu.state["rects"];
    json browse = menu;
    for (const json& e : click_on(with_menu.state, "menu_open_labels")) browse.push_back(e);
    browse.push_back({{"type", "wait"}, {"frames", 5}});
    const ExplorerRun browsing = run_explorer(dir, {scene}, browse);
    ASSERT_TRUE(browsing.state["rects"].contains("browser:aal.nii.gz"))
        << "the browser opens in the scan's folder: " << browsing.state["rects"];

    json events = browse;
    for (const json& e : click_on(browsing.state, "browser:aal.nii.gz")) events.push_back(e);
    events.push_back({{"type", "wait"}, {"frames", 5}});
    for (const json& e : click_on(browsing.state, "browser_open")) events.push_back(e);
    settle_and_shoot(events, dir, "opened");
    events.push_back(key("Z", true));
    settle_and_shoot(events, dir, "undone");
    const ExplorerRun r = run_explorer(dir, {scene}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json opened = read_json(dir + "/opened.json");
    EXPECT_EQ(opened["scene"]["labels"]["path"], kTemplates + "/aal.nii.gz");
    EXPECT_EQ(opened["labels"]["loaded"], 116) << opened["message"];
    EXPECT_TRUE(opened["rects"].contains("labels_filter"));
    EXPECT_NE(opened["message"]["text"].get<std::string>().find("Label map aal.nii.gz: 116 labels."), std::string::npos)
        << opened["message"];
    const json undone = read_json(dir + "/undone.json");
    EXPECT_EQ(undone["scene"]["labels"]["path"], "");
    EXPECT_TRUE(undone["labels"]["loaded"].is_null());
}

}  // namespace
}  // namespace vs::testing
