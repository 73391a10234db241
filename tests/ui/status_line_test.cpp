// The status line tells the truth, end to end under Xvfb: undo, redo, moves and deletes are
// reported, seeds keep their numbers after a delete and across a save and reopen, a failed open
// puts back the open file's path, and a reopened session lights the plane it shows.
#include <filesystem>

#include <gtest/gtest.h>

#include "replay_events.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

std::string message_of(const json& state) { return state.at("message").at("text").get<std::string>(); }

TEST(ExplorerStatus, SeedsKeepTheirNumbersAndUndoRedoMovesAndDeletesAreReported) {
    const std::string dir = test_folder("status_seeds");
    const std::string scene = dir + "/small.vseeds.json";
    write_small_scene(scene);
    const ExplorerRun layout = layout_run(dir, scene);
    const auto s = rect_of(layout.state, "slicer");
    const auto c = centre_of(layout.state, "slicer");
    const float h = s[3] - s[1];
    const std::array<float, 2> p2{c[0], c[1] - 0.2f * h}, p3{c[0] - 0.15f * h, c[1]}, p4{c[0] + 0.15f * h, c[1]};
    json events = {{{"type", "wait_idle"}}};
    click(events, p2);  // seed 2
    click(events, p3);  // seed 3
    settle_and_shoot(events, dir, "three");
    const ExplorerRun three_layout = run_explorer(dir, {scene}, events);  // where the seed list's rows are
    ASSERT_EQ(three_layout.exit_code, 0) << three_layout.log;
    click(events, centre_of(three_layout.state, "Seed 1"));  // select seed 1 in the list
    events.push_back(kPark);
    events.push_back(key("Delete"));
    settle_and_shoot(events, dir, "deleted");
    click(events, p4);  // a new seed
    settle_and_shoot(events, dir, "planted");
    events.push_back(key("Z", true));
    settle_and_shoot(events, dir, "undone");
    events.push_back(key("Z", true, true));
    settle_and_shoot(events, dir, "redone");
    drag(events, p4, {p4[0] + 30.0f, p4[1] + 10.0f});  // seed 4's cross
    settle_and_shoot(events, dir, "moved");
    events.push_back(key("S", true));  // the scene is the user's own: saved in place
    events.push_back({{"type", "wait"}, {"frames", 3}});
    const ExplorerRun r = run_explorer(dir, {scene}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;

    const json deleted = read_json(dir + "/deleted.json");
    EXPECT_EQ(message_of(deleted), "Deleted seed 1.");
    EXPECT_EQ(deleted["seed_numbers"], json({2, 3})) << "seed 2 stays seed 2";
    const json planted = read_json(dir + "/planted.json");
    EXPECT_EQ(message_of(planted), "Planted seed 4.") << "a new number, never one used before";
    EXPECT_EQ(planted["seed_numbers"], json({2, 3, 4}));
    EXPECT_EQ(message_of(read_json(dir + "/undone.json")), "Undid: planted seed 4.");
    EXPECT_EQ(message_of(read_json(dir + "/redone.json")), "Redid: planted seed 4.");
    const json moved = read_json(dir + "/moved.json");
    EXPECT_EQ(message_of(moved), "Moved seed 4.");
    EXPECT_EQ(moved["seed_numbers"], json({2, 3, 4}));

    const ExplorerRun reopened = run_explorer(dir, {scene, "--screenshot", dir + "/reopened.png"});
    ASSERT_EQ(reopened.exit_code, 0) << reopened.log;
    EXPECT_EQ(reopened.state["seed_numbers"], json({2, 3, 4})) << "the numbers are saved with the session";
    EXPECT_TRUE(reopened.state["rects"].contains("Seed 4"));
    EXPECT_FALSE(reopened.state["rects"].contains("Seed 1"));
}

TEST(ExplorerStatus, AFailedOpenPutsTheOpenFilesPathBackInTheField) {
    const std::string dir = test_folder("status_failed_open");
    const std::string scene = dir + "/small.vseeds.json", bad = dir + "/no_such_volume.nrrd";
    write_small_scene(scene);
    const ExplorerRun layout = layout_run(dir, scene);
    json events = {{{"type", "wait_idle"}}};
    click(events, centre_of(layout.state, "open_field"));
    events.push_back(key("A", true));  // replace what the field holds
    events.push_back({{"type", "text"}, {"text", bad}});
    events.push_back(key("Enter"));
    settle_and_shoot(events, dir, "failed");
    const ExplorerRun r = run_explorer(dir, {scene}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_TRUE(r.state["message"]["error"].get<bool>()) << r.state["message"];
    EXPECT_NE(message_of(r.state).find("no_such_volume"), std::string::npos) << "the error names the bad file";
    EXPECT_EQ(r.state["open_path"], scene) << "the field shows the file that is open";
    EXPECT_EQ(r.state["scene"]["volume"], layout.state["scene"]["volume"]);
}

TEST(ExplorerStatus, AReopenedSessionLightsThePlaneItShows) {
    const std::string dir = test_folder("status_orientation");
    const std::string scene = dir + "/small.vseeds.json";
    write_small_scene(scene);
    const ExplorerRun layout = layout_run(dir, scene);
    EXPECT_EQ(layout.state["slice"]["highlighted"], "axial");
    json events = {{{"type", "wait_idle"}}};
    click(events, centre_of(layout.state, "slicer Coronal"));
    settle_and_shoot(events, dir, "coronal");
    events.push_back(key("S", true));
    events.push_back({{"type", "wait"}, {"frames", 3}});
    const ExplorerRun r = run_explorer(dir, {scene}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    ASSERT_EQ(read_json(dir + "/coronal.json")["slice"]["highlighted"], "coronal");
    const ExplorerRun reopened = run_explorer(dir, {scene, "--screenshot", dir + "/reopened.png"});
    ASSERT_EQ(reopened.exit_code, 0) << reopened.log;
    EXPECT_EQ(reopened.state["slice"]["normal"], read_json(dir + "/coronal.json")["slice"]["normal"]);
    EXPECT_EQ(reopened.state["slice"]["highlighted"], "coronal") << "not Axial over a coronal plane";
}

}  // namespace
}  // namespace vs::testing
