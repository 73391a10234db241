// The explorer's editing gestures end to end under Xvfb: undo and redo restore identical
// renders, seed handles in the slicer, the slice plane in 3D, picking on a matte-dimmed
// surface, splitters that persist, and Save As for a shipped scene.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/util/image_io.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

// Pixels that differ between two screenshots in the named views.
int changed_pixels(const std::string& dir, const std::string& a, const std::string& b, const json& layout) {
    const Image ia = read_image(dir + "/" + a + ".png"), ib = read_image(dir + "/" + b + ".png");
    return diff_in_rect(ia, ib, rect_of(layout, "render")).total + diff_in_rect(ia, ib, rect_of(layout, "slicer")).total;
}

ExplorerRun layout_run(const std::string& dir, const std::string& scene) {
    const ExplorerRun r = run_explorer(dir, {scene, "--screenshot", dir + "/layout.png"});
    EXPECT_EQ(r.exit_code, 0) << r.log;
    return r;
}

TEST(ExplorerUndo, UndoAndRedoRestoreIdenticalRendersAfterASeedPlantAndAMarkerDrag) {
    const std::string dir = test_folder("undo_seed");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = layout_run(dir, dir + "/small.vseeds.json");
    const auto s = rect_of(layout.state, "slicer");
    const auto c = centre_of(layout.state, "slicer");
    const std::array<float, 2> plant{c[0], c[1] - 0.2f * (s[3] - s[1])};
    const std::array<float, 2> moved{plant[0] + 40.0f, plant[1] + 10.0f};
    json events = {{{"type", "wait_idle"}}};
    settle_and_shoot(events, dir, "before");
    click(events, plant);  // a click plants a new seed
    settle_and_shoot(events, dir, "planted");
    drag(events, plant, moved);  // the new seed's cross: the seed moves, the plane does not turn
    settle_and_shoot(events, dir, "dragged");
    events.push_back(key("Z", true));
    settle_and_shoot(events, dir, "undo1");
    events.push_back(key("Z", true));
    settle_and_shoot(events, dir, "undo2");
    events.push_back(key("Z", true, true));
    settle_and_shoot(events, dir, "redo1");
    events.push_back(key("Y", true));
    settle_and_shoot(events, dir, "redo2");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;

    const json planted = read_json(dir + "/planted.json"), dragged = read_json(dir + "/dragged.json");
    ASSERT_EQ(planted["seeds"].size(), 2u);
    ASSERT_EQ(dragged["seeds"].size(), 2u) << "dragging the marker adds no seed";
    EXPECT_EQ(dragged["slice"], planted["slice"]) << "dragging a marker must not turn the plane";
    EXPECT_EQ(dragged["seeds"][0], planted["seeds"][0]) << "the other seed stays";
    EXPECT_NE(dragged["seeds"][1]["position"], planted["seeds"][1]["position"]);
    EXPECT_NE(render_path(dragged), RenderPath::fresh) << "a seed move re-composites or overlays";

    EXPECT_GT(changed_pixels(dir, "before", "planted", layout.state), 100);
    EXPECT_GT(changed_pixels(dir, "planted", "dragged", layout.state), 100);
    EXPECT_EQ(changed_pixels(dir, "undo1", "planted", layout.state), 0) << "undo of the drag";
    EXPECT_EQ(changed_pixels(dir, "undo2", "before", layout.state), 0) << "undo of the plant";
    EXPECT_EQ(changed_pixels(dir, "redo1", "planted", layout.state), 0) << "redo of the plant";
    EXPECT_EQ(changed_pixels(dir, "redo2", "dragged", layout.state), 0) << "redo of the drag";
    EXPECT_EQ(read_json(dir + "/undo2.json")["seeds"], json(layout.state["seeds"]));
    EXPECT_NE(render_path(read_json(dir + "/undo1.json")), RenderPath::fresh) << "undo goes through the overlay";
}

TEST(ExplorerUndo, UndoAndRedoRestoreIdenticalRendersAfterAMapEdit) {
    const std::string dir = test_folder("undo_map");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = layout_run(dir, dir + "/small.vseeds.json");
    const auto m = rect_of(layout.state, "opacity_map");
    const std::array<float, 2> point{m[0] + 0.2f * (m[2] - m[0]), m[1] + 40.0f};
    json events = {{{"type", "wait_idle"}}};
    settle_and_shoot(events, dir, "before");
    click(events, point);  // adds an opacity point: the skin shows more
    settle_and_shoot(events, dir, "edited");
    events.push_back(key("Z", true));
    settle_and_shoot(events, dir, "undone");
    events.push_back(key("Y", true));
    settle_and_shoot(events, dir, "redone");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(read_json(dir + "/edited.json")["scene"]["opacity_map"]["points"].size(),
              layout.state["scene"]["opacity_map"]["points"].size() + 1);
    const Image before = read_image(dir + "/before.png"), edited = read_image(dir + "/edited.png");
    EXPECT_GT(diff_in_rect(before, edited, rect_of(layout.state, "render")).total, 100);
    EXPECT_EQ(diff_in_rect(before, read_image(dir + "/undone.png"), rect_of(layout.state, "render")).total, 0);
    EXPECT_EQ(diff_in_rect(edited, read_image(dir + "/redone.png"), rect_of(layout.state, "render")).total, 0);
    EXPECT_EQ(read_json(dir + "/undone.json")["scene"]["opacity_map"], layout.state["scene"]["opacity_map"]);
}

TEST(ExplorerViews, TheSlicePlaneIsDrawnInTheRenderViewAndPToggles) {
    const std::string dir = test_folder("plane_in_3d");
    write_small_scene(dir + "/small.vseeds.json");
    json events = {{{"type", "wait_idle"}}};
    settle_and_shoot(events, dir, "with_plane");
    events.push_back(key("P"));
    settle_and_shoot(events, dir, "without_plane");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_TRUE(read_json(dir + "/with_plane.json")["show_slice_plane"].get<bool>());
    EXPECT_FALSE(r.state["show_slice_plane"].get<bool>());
    const auto rect = rect_of(r.state, "render");
    const Image with = read_image(dir + "/with_plane.png"), without = read_image(dir + "/without_plane.png");
    // The outline is drawn in amber (red and green well above blue) where the image has none.
    int amber_with = 0, amber_without = 0;
    for (int y = int(rect[1]); y < int(rect[3]); ++y)
        for (int x = int(rect[0]); x < int(rect[2]); ++x) {
            auto amber = [](glm::vec3 c) { return c.x > 0.7f && c.y > 0.5f && c.z < 0.45f; };
            amber_with += amber(with.at(x, y));
            amber_without += amber(without.at(x, y));
        }
    EXPECT_GT(amber_with, 200);
    EXPECT_LT(amber_without, amber_with / 10);
}

TEST(ExplorerPicking, CtrlClickOnAMatteDimmedSurfacePlantsASeedAndClearsTheError) {
    const std::string dir = test_folder("pick_dimmed");
    write_small_scene(dir + "/small.vseeds.json", 0.05);  // the head is dimmed to a ghost
    const ExplorerRun layout = layout_run(dir, dir + "/small.vseeds.json");
    const auto rect = rect_of(layout.state, "render");
    json events = {{{"type", "wait_idle"}}};
    click(events, {rect[0] + 3.0f, rect[1] + 3.0f}, {{"ctrl", true}});  // the corner shows nothing
    settle_and_shoot(events, dir, "missed");
    click(events, centre_of(layout.state, "render"), {{"ctrl", true}});
    settle_and_shoot(events, dir, "picked");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json missed = read_json(dir + "/missed.json");
    EXPECT_TRUE(missed["message"]["error"].get<bool>()) << missed["message"];
    EXPECT_EQ(missed["seeds"].size(), 1u);
    ASSERT_EQ(r.state["seeds"].size(), 2u) << r.state["message"];
    EXPECT_FALSE(r.state["message"]["error"].get<bool>()) << "a success clears the error: " << r.state["message"];
}

TEST(ExplorerLayout, ASplitterDragResizesThePanesAndTheSizesPersist) {
    const std::string dir = test_folder("splitter");
    write_small_scene(dir + "/small.vseeds.json");
    const std::string config = dir + "/config";
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--config-dir", config,
                                                  "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const auto bar = centre_of(layout.state, "split_views");
    json events = {{{"type", "wait_idle"}}};
    drag(events, bar, {bar[0] + 80.0f, bar[1]});
    settle_and_shoot(events, dir, "dragged");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json", "--config-dir", config}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const auto before = rect_of(layout.state, "slicer"), after = rect_of(r.state, "slicer");
    EXPECT_NEAR((after[2] - after[0]) - (before[2] - before[0]), 80.0f, 12.0f) << "the slicer grew by the drag";
    EXPECT_TRUE(std::filesystem::exists(config + "/layout.json"));
    const ExplorerRun again = run_explorer(dir, {dir + "/small.vseeds.json", "--config-dir", config,
                                                 "--screenshot", dir + "/again.png"});
    ASSERT_EQ(again.exit_code, 0) << again.log;
    EXPECT_EQ(rect_of(again.state, "slicer"), after) << "the next run starts with the dragged sizes";
}

TEST(ExplorerSessions, SavingAShippedSceneGoesToSaveAs) {
    const std::string dir = test_folder("save_shipped");
    std::filesystem::create_directories(dir + "/assets");
    const std::string shipped = dir + "/assets/small.vseeds.json", copy = dir + "/mine.vseeds.json";
    write_small_scene(shipped);
    const auto stamp = std::filesystem::last_write_time(shipped);
    json events = {{{"type", "wait_idle"}}, key("S", true), {{"type", "wait"}, {"frames", 5}},
                   {{"type", "state"}, {"path", dir + "/asked.json"}},
                   key("A", true),  // select the proposed name in the focused field
                   {{"type", "text"}, {"text", copy}}, key("Enter"), {{"type", "wait"}, {"frames", 5}}};
    const ExplorerRun r = run_explorer(dir, {shipped}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_TRUE(read_json(dir + "/asked.json")["save_as_open"].get<bool>()) << "Ctrl+S on a shipped scene asks";
    EXPECT_EQ(std::filesystem::last_write_time(shipped), stamp) << "the shipped scene is untouched";
    ASSERT_TRUE(std::filesystem::exists(copy)) << r.state["message"];
    EXPECT_TRUE(std::filesystem::exists(dir + "/mine.vseeds.explorer.json")) << "the slice plane and selection too";
    EXPECT_FALSE(r.state["save_as_open"].get<bool>());
    EXPECT_NE(r.state["message"]["text"].get<std::string>().find(std::filesystem::absolute(copy).string()),
              std::string::npos);
}

}  // namespace
}  // namespace vs::testing
