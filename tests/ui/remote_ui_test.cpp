// The explorer on a vseeds-server session under Xvfb: `--connect` shows the server's volume (the
// slicer's slice and the render come from the server), a click in the slicer plants a seed (its
// focus maps from the server) and a click in the opacity plot edits its map, each rendered by
// the server; the picture
// equals the one the explorer renders locally for the same scene, and the HUD with the server's
// round trip fits in the render pane. A wrong token is refused with
// the server's reason.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "remote_ui_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;
using server_test::ServerProcess;

TEST(ExplorerRemote, ASeedPlantedAndAMapEditedOverAConnectionRenderAsLocally) {
    const std::string dir = test_folder("remote_plant");
    const ConnectedLayout c = connect_to_small_scene(dir);
    ASSERT_TRUE(c.server->started()) << c.server->log();
    ASSERT_EQ(c.layout.exit_code, 0) << c.layout.log;
    const std::string& address = c.address;
    const json& layout = c.layout.state;
    EXPECT_NE(layout["message"]["text"].get<std::string>().find("Connected to " + address), std::string::npos)
        << layout["message"];
    EXPECT_EQ(layout["link"]["remote"], true);
    EXPECT_EQ(layout["link"]["connected"], true);
    // The server's memory, as the information pane shows it: one process, one peak.
    ASSERT_EQ(layout["link"]["stages"]["peak_rss_bytes"].size(), 1u) << layout["link"];
    EXPECT_GT(layout["link"]["stages"]["peak_rss_bytes"][0].get<std::uint64_t>(), std::uint64_t(8) << 20);
    EXPECT_EQ(layout["volume"]["name"], "head");
    EXPECT_EQ(layout["render"]["error"], "");
    EXPECT_EQ(layout["render"]["shown_version"], layout["render"]["published_version"]);

    json events = {{{"type", "wait_idle"}}};
    click(events, centre_of(layout, "slicer"));
    settle_and_shoot(events, dir, "planted");
    const auto m = rect_of(layout, "opacity_map");
    click(events, {m[0] + 0.5f * (m[2] - m[0]), m[1] + 40.0f});
    settle_and_shoot(events, dir, "edited");
    const ExplorerRun r = run_explorer(dir, {"--connect", address}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json planted = read_json(dir + "/planted.json");
    const json edited = read_json(dir + "/edited.json");
    ASSERT_EQ(planted["seeds"].size(), 1u) << planted["message"];
    EXPECT_NE(planted["message"]["text"].get<std::string>().find("Planted seed 1"), std::string::npos);
    // The server's focus maps reached the seed, as a local planting gives them, and the Maps
    // panel edits them.
    EXPECT_TRUE(planted["seeds"][0].contains("opacity_map")) << planted["seeds"][0];
    EXPECT_EQ(planted["maps_target"], 0);
    EXPECT_NE(edited["seeds"][0]["opacity_map"], planted["seeds"][0]["opacity_map"]);
    EXPECT_EQ(edited["render"]["error"], "");
    EXPECT_EQ(edited["render"]["shown_version"], edited["render"]["published_version"]);
    EXPECT_TRUE(c.server->log_shows("client welcomed", 1000));

    // The HUD, the server's round trip included, keeps inside the render pane (1100 px wide in
    // these runs, the Maps pane below it): it shortens its words or wraps rather than running off.
    const auto hud = rect_of(edited, "hud");
    EXPECT_LE(hud[2], 1100.0f) << "the HUD runs off the window";
    EXPECT_LE(hud[3], rect_of(edited, "split_maps")[1]) << "the HUD runs into the Maps pane";
    EXPECT_GT(hud[3] - hud[1], 0.0f);

    // The same scene opened locally: the render view shows the same picture (the selected
    // seed's outline aside: which seed a scene file selects is its own affair).
    const RegionDiff d = against_local_open(dir, "edited", edited, dir + "/edited.png");
    EXPECT_EQ(d.total, 0) << d.outside << " of them outside the seed's outline";
}

// Ctrl+O while connected, then `entry` of the server's folder selected and opened.
json open_server_entry(const json& layout, const std::string& entry) {
    json events = {{{"type", "wait_idle"}}, {{"type", "key"}, {"key", "O"}, {"ctrl", true}}, {{"type", "wait"}, {"frames", 5}},
                   {{"type", "wait_idle"}}};
    for (const json& e : replay::click_on(layout, "browser:" + entry)) events.push_back(e);
    events.push_back({{"type", "wait"}, {"frames", 5}});
    for (const json& e : replay::click_on(layout, "browser_open")) events.push_back(e);
    events.push_back({{"type", "wait"}, {"frames", 5}});
    events.push_back({{"type", "wait_idle"}});
    return events;
}

TEST(ExplorerRemote, TheOpenDialogListsTheServersFilesOpensItsSceneAndRefusesAnotherVolume) {
    const std::string dir = test_folder("remote_files");
    write_small_scene(dir + "/small.vseeds.json", 0.2, false);
    std::filesystem::create_directories(dir + "/served");
    write_small_scene(dir + "/served/served_scene.vseeds.json", 0.45, true);
    std::ofstream(dir + "/served/ball.raw") << "not read here";
    ServerProcess server({dir + "/small.vseeds.json", "--listen", "127.0.0.1:0", "--files", dir + "/served"});
    ASSERT_TRUE(server.started()) << server.log();
    const std::string address = "127.0.0.1:" + std::to_string(server.port());

    // The dialog opened: the server's folder (only the server's --files folder holds these).
    const json open_only = {{{"type", "wait_idle"}}, {{"type", "key"}, {"key", "O"}, {"ctrl", true}},
                            {{"type", "wait"}, {"frames", 5}}, {{"type", "wait_idle"}}};
    const ExplorerRun browsing = run_explorer(dir, {"--connect", address}, open_only);
    ASSERT_EQ(browsing.exit_code, 0) << browsing.log;
    const json& rects = browsing.state["rects"];
    ASSERT_TRUE(rects.contains("browser:served_scene.vseeds.json")) << rects;
    ASSERT_TRUE(rects.contains("browser:ball.raw")) << rects;
    EXPECT_FALSE(rects.contains("browser:small.vseeds.json")) << "this machine's folder is not shown";

    const ExplorerRun volume = run_explorer(dir, {"--connect", address}, open_server_entry(browsing.state, "ball.raw"));
    ASSERT_EQ(volume.exit_code, 0) << volume.log;
    const json& refused = volume.state["message"];
    EXPECT_TRUE(refused["error"].get<bool>()) << refused;
    EXPECT_NE(refused["text"].get<std::string>().find("the server holds one volume"), std::string::npos) << refused;
    EXPECT_EQ(volume.state["link"]["connected"], true);

    const ExplorerRun scene =
        run_explorer(dir, {"--connect", address}, open_server_entry(browsing.state, "served_scene.vseeds.json"));
    ASSERT_EQ(scene.exit_code, 0) << scene.log;
    EXPECT_NE(scene.state["message"]["text"].get<std::string>().find("Opened served_scene.vseeds.json from the server"),
              std::string::npos)
        << scene.state["message"];
    EXPECT_EQ(scene.state["scene"]["matte"]["mn"], 0.45);
    EXPECT_EQ(scene.state["seeds"].size(), 1u);
    EXPECT_EQ(scene.state["link"]["connected"], true);
    EXPECT_EQ(scene.state["render"]["error"], "");
    EXPECT_EQ(scene.state["render"]["shown_version"], scene.state["render"]["published_version"]);
}

TEST(ExplorerRemote, AWrongTokenIsShownWithTheServersReason) {
    const std::string dir = test_folder("remote_token");
    write_small_scene(dir + "/small.vseeds.json", 0.2, false);
    ServerProcess server({dir + "/small.vseeds.json", "--listen", "127.0.0.1:0", "--token", "right"});
    ASSERT_TRUE(server.started()) << server.log();
    const ExplorerRun r = run_explorer(dir, {"--connect", "127.0.0.1:" + std::to_string(server.port()), "--token",
                                             "wrong", "--screenshot", dir + "/refused.png"});
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["link"]["connected"], false);
    EXPECT_NE(r.state["link"]["problem"].get<std::string>().find("token is wrong"), std::string::npos) << r.state["link"];
    EXPECT_EQ(r.state["message"]["error"], true);
    EXPECT_NE(r.state["message"]["text"].get<std::string>().find("token is wrong"), std::string::npos);
    EXPECT_FALSE(r.state.contains("volume"));
}

}  // namespace
}  // namespace vs::testing
