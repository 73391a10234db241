// Input that is never lost and quitting with unsaved changes, end to end under Xvfb: a click and
// Ctrl+Z tapped within one slow frame are both acted on, Return tapped in a slow frame ends a
// field's editing so the next shortcut works, and Ctrl+Q or closing the window with an unsaved
// seed asks Save, Discard or Cancel.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/scene_file/scene_json.h"
#include "replay_events.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

// A point on the slicer above its centre, inside the small scene's volume and clear of its seed.
std::array<float, 2> plant_point(const json& layout) {
    const auto s = rect_of(layout, "slicer");
    const auto c = centre_of(layout, "slicer");
    return {c[0], c[1] - 0.2f * (s[3] - s[1])};
}

TEST(ExplorerInput, AClickAndCtrlZTappedWithinOneSlowFrameAreBothActedOn) {
    const std::string dir = test_folder("tap_in_slow_frame");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = layout_run(dir, dir + "/small.vseeds.json");
    json events = {{{"type", "wait_idle"}}, at(plant_point(layout.state)), stall(300),
                   {{"type", "click"}, {"button", 0}}};  // pressed and released within the stalled frame
    settle_and_shoot(events, dir, "planted");
    events.push_back(stall(300));
    events.push_back(tap("Z", true));
    settle_and_shoot(events, dir, "undone");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json planted = read_json(dir + "/planted.json");
    EXPECT_EQ(planted["seeds"].size(), 2u) << "the click plants a seed: " << planted["message"];
    EXPECT_EQ(r.state["seeds"].size(), 1u) << "the tap undoes it: " << r.state["message"];
}

TEST(ExplorerInput, ReturnTappedInASlowFrameEndsTheFieldsEditingAndTheNextShortcutWorks) {
    const std::string dir = test_folder("return_in_slow_frame");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = layout_run(dir, dir + "/small.vseeds.json");
    json events = {{{"type", "wait_idle"}}};
    click(events, centre_of(layout.state, "export_field"));
    events.push_back({{"type", "text"}, {"text", "shot.png"}});
    events.push_back(stall(300));
    events.push_back(tap("Enter"));  // exports, and ends the field's editing
    events.push_back(tap("P"));      // the slice plane in 3D: off
    settle_and_shoot(events, dir, "after");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_TRUE(std::filesystem::exists(dir + "/shot.png")) << r.state["message"];
    EXPECT_FALSE(r.state["show_slice_plane"].get<bool>()) << "P went to the field, not to the explorer";
}

// Plants a seed (an unsaved change) and waits until the explorer is idle.
json plant_then(const json& layout) {
    json events = {{{"type", "wait_idle"}}};
    click(events, plant_point(layout));
    events.push_back(kPark);
    events.push_back({{"type", "wait_idle"}});
    return events;
}

// Events that would leave a mark if the explorer did not quit before them.
void after_quit(json& events, const std::string& dir) {
    events.push_back({{"type", "wait"}, {"frames", 30}});
    events.push_back({{"type", "screenshot"}, {"path", dir + "/still_running.png"}});
}

TEST(ExplorerQuit, WithNothingChangedCtrlQQuitsAtOnce) {
    const std::string dir = test_folder("quit_unchanged");
    write_small_scene(dir + "/small.vseeds.json");
    json events = {{{"type", "wait_idle"}}, key("Q", true)};
    after_quit(events, dir);
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_FALSE(std::filesystem::exists(dir + "/still_running.png")) << "Ctrl+Q quits";
    EXPECT_FALSE(r.state["unsaved"].get<bool>());
    EXPECT_FALSE(r.state["unsaved_prompt_open"].get<bool>());
}

TEST(ExplorerQuit, AnUnsavedSeedAsksOnCloseQuitAndOpenAndCancelKeepsTheSession) {
    const std::string dir = test_folder("quit_cancel");
    write_small_scene(dir + "/small.vseeds.json");
    write_small_scene(dir + "/other.vseeds.json");
    const ExplorerRun layout = layout_run(dir, dir + "/small.vseeds.json");
    json events = plant_then(layout.state);
    events.push_back({{"type", "close"}});  // the window manager's close button
    events.push_back({{"type", "wait"}, {"frames", 5}});
    events.push_back({{"type", "screenshot"}, {"path", dir + "/asked_close.png"}});
    events.push_back({{"type", "state"}, {"path", dir + "/asked_close.json"}});
    events.push_back(key("Escape"));
    settle_and_shoot(events, dir, "cancelled_close");
    events.push_back(key("Q", true));
    events.push_back({{"type", "wait"}, {"frames", 5}});
    events.push_back({{"type", "state"}, {"path", dir + "/asked_quit.json"}});
    events.push_back(key("Escape"));
    events.push_back({{"type", "drop"}, {"path", dir + "/other.vseeds.json"}});
    events.push_back({{"type", "wait"}, {"frames", 5}});
    events.push_back({{"type", "state"}, {"path", dir + "/asked_open.json"}});
    events.push_back(key("Escape"));
    settle_and_shoot(events, dir, "kept");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    for (const char* asked : {"asked_close", "asked_quit", "asked_open"}) {
        const json s = read_json(dir + "/" + asked + ".json");
        EXPECT_TRUE(s["unsaved_prompt_open"].get<bool>()) << asked;
        EXPECT_TRUE(s["unsaved"].get<bool>()) << asked;
    }
    const json cancelled = read_json(dir + "/cancelled_close.json");
    EXPECT_FALSE(cancelled["unsaved_prompt_open"].get<bool>());
    EXPECT_EQ(cancelled["seeds"].size(), 2u) << "Cancel keeps the session and its seed";
    EXPECT_EQ(r.state["seeds"].size(), 2u) << "the other scene was not opened";
    EXPECT_EQ(r.state["scene"]["volume"], layout.state["scene"]["volume"]);
    EXPECT_TRUE(r.state["unsaved"].get<bool>());
    EXPECT_EQ(r.state["open_path"], dir + "/small.vseeds.json") << "the field names the file still open";
    EXPECT_EQ(scene_from_json(read_json(dir + "/small.vseeds.json")).matte.seeds.size(), 1u) << "nothing saved";
}

// The prompt's buttons, placed by a run of `args` that stops with the prompt open.
json prompt_layout(const std::string& dir, const json& layout, const std::vector<std::string>& args) {
    json events = plant_then(layout);
    events.push_back(key("Q", true));
    events.push_back({{"type", "wait"}, {"frames", 5}});
    events.push_back({{"type", "state"}, {"path", dir + "/prompt.json"}});
    const ExplorerRun r = run_explorer(dir, args, events);
    EXPECT_EQ(r.exit_code, 0) << r.log;
    return read_json(dir + "/prompt.json");
}

TEST(ExplorerQuit, DiscardQuitsWithoutSavingAndSaveWritesTheSessionThenQuits) {
    const std::string dir = test_folder("quit_answer");
    const std::string scene = dir + "/small.vseeds.json";
    write_small_scene(scene);
    const ExplorerRun layout = layout_run(dir, scene);
    const json prompt = prompt_layout(dir, layout.state, {scene});
    ASSERT_TRUE(prompt["unsaved_prompt_open"].get<bool>());
    for (const char* answer : {"unsaved_discard", "unsaved_save"}) {
        json events = plant_then(layout.state);
        events.push_back(key("Q", true));
        events.push_back({{"type", "wait"}, {"frames", 5}});
        click(events, centre_of(prompt, answer));
        after_quit(events, dir);
        const ExplorerRun r = run_explorer(dir, {scene}, events);
        ASSERT_EQ(r.exit_code, 0) << answer << r.log;
        EXPECT_FALSE(std::filesystem::exists(dir + "/still_running.png")) << answer << " quits";
        const std::size_t saved = scene_from_json(read_json(scene)).matte.seeds.size();
        EXPECT_EQ(saved, std::string(answer) == "unsaved_save" ? 2u : 1u) << answer;
    }
}

TEST(ExplorerQuit, SaveWithNoFileOfItsOwnGoesThroughSaveAsAndQuitsOnceSaved) {
    const std::string dir = test_folder("quit_save_as");
    const std::string copy = dir + "/mine.vseeds.json";
    const ExplorerRun layout = run_explorer(dir, {"--screenshot", dir + "/layout.png"});  // the head phantom
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const json prompt = prompt_layout(dir, layout.state, {});
    ASSERT_TRUE(prompt["unsaved_prompt_open"].get<bool>()) << prompt["message"];
    json events = plant_then(layout.state);
    events.push_back(key("Q", true));
    events.push_back({{"type", "wait"}, {"frames", 5}});
    click(events, centre_of(prompt, "unsaved_save"));
    events.push_back({{"type", "wait"}, {"frames", 5}});
    events.push_back({{"type", "state"}, {"path", dir + "/save_as.json"}});
    events.push_back(key("A", true));  // select the proposed name in the focused field
    events.push_back({{"type", "text"}, {"text", copy}});
    events.push_back(key("Enter"));
    after_quit(events, dir);
    const ExplorerRun r = run_explorer(dir, {}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_TRUE(read_json(dir + "/save_as.json")["save_as_open"].get<bool>()) << "Save asks for a file first";
    ASSERT_TRUE(std::filesystem::exists(copy)) << r.state["message"];
    EXPECT_EQ(scene_from_json(read_json(copy)).matte.seeds.size(), layout.state["seeds"].size() + 1);
    EXPECT_FALSE(std::filesystem::exists(dir + "/still_running.png")) << "the quit goes on once saved";
}

}  // namespace
}  // namespace vs::testing
