// A whole session over a connection under Xvfb: seeds planted and moved, both maps edited, undo
// and redo, Save As and an export, all rendered by a vseeds-server; the saved session opened
// locally shows the same picture, and vseeds-render makes the picture the explorer was sent.
// A session saved while connected names its server: it opens there again, opens locally where
// its volume's path exists, and says which server holds it where the path does not.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/util/image_io.h"
#include "remote_ui_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;
using server_test::ServerProcess;

constexpr double kOneStep = 1.0 / 255.0 + 1e-6;  // the wire's srgb8 against a local render

// Pixels of two screenshots inside `rect` that differ by more than one 8-bit step.
int pixels_differing(const std::string& a, const std::string& b, const std::array<float, 4>& rect) {
    return diff_in_rect(read_image(a), read_image(b), rect, {}, kOneStep).total;
}

void save_as(json& events, const std::string& path) {
    events.push_back(key("S", true, true));
    events.push_back({{"type", "wait"}, {"frames", 5}});
    events.push_back(key("A", true));  // the proposed name, selected in the focused field
    events.push_back({{"type", "text"}, {"text", path}});
    events.push_back(key("Enter"));
    events.push_back({{"type", "wait"}, {"frames", 3}});
}

TEST(ExplorerRemoteSession, EditsUndoAndASavedSessionOverAConnectionShowAsTheyDoLocally) {
    const std::string dir = test_folder("remote_session");
    const ConnectedLayout connected = connect_to_small_scene(dir);
    ASSERT_TRUE(connected.server->started()) << connected.server->log();
    ASSERT_EQ(connected.layout.exit_code, 0) << connected.layout.log;
    const std::string& address = connected.address;
    const json& layout = connected.layout.state;
    ASSERT_EQ(layout["link"]["connected"], true) << layout["link"];

    json events = {{{"type", "wait_idle"}}};
    const std::array<float, 2> c = centre_of(layout, "slicer");
    click(events, c);  // seed 1, with its focus maps from the server
    settle_and_shoot(events, dir, "planted");
    drag(events, c, {c[0] + 30.0f, c[1] + 12.0f});  // its cross, along the slicer's plane
    settle_and_shoot(events, dir, "moved");
    const auto m = rect_of(layout, "opacity_map");
    click(events, {m[0] + 0.5f * (m[2] - m[0]), m[1] + 40.0f});  // a point in the seed's opacity map
    settle_and_shoot(events, dir, "opacity");
    const auto bar = rect_of(layout, "colour_bar");
    click(events, {bar[0] + 0.7f * (bar[2] - bar[0]), 0.5f * (bar[1] + bar[3])});  // a new key, selected
    events.push_back({{"type", "wait"}, {"frames", 3}});
    const auto rgb = rect_of(layout, "colour_key_colour");
    const std::array<float, 2> red{rgb[0] + 25.0f, 0.5f * (rgb[1] + rgb[3])};
    drag(events, red, {red[0] - 100.0f, red[1]});  // its red dragged down by about 0.4
    settle_and_shoot(events, dir, "edited");
    for (int i = 0; i < 2; ++i) events.push_back(key("Z", true));  // the red, then the key
    settle_and_shoot(events, dir, "undone");
    for (int i = 0; i < 2; ++i) events.push_back(key("Z", true, true));
    settle_and_shoot(events, dir, "redone");
    const std::string saved = dir + "/connected.vseeds.json";
    save_as(events, saved);
    events.push_back(key("E", true));  // the picture the server sent, as connected.png beside it
    settle_and_shoot(events, dir, "saved");
    const ExplorerRun r = run_explorer(dir, {"--connect", address}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;

    const json planted = read_json(dir + "/planted.json"), moved = read_json(dir + "/moved.json");
    const json opacity = read_json(dir + "/opacity.json"), edited = read_json(dir + "/edited.json");
    const json undone = read_json(dir + "/undone.json"), redone = read_json(dir + "/redone.json");
    ASSERT_EQ(planted["seeds"].size(), 1u) << planted["message"];
    ASSERT_TRUE(planted["seeds"][0].contains("opacity_map")) << "the server's focus maps reached the seed";
    EXPECT_NE(moved["seeds"][0]["position"], planted["seeds"][0]["position"]);
    EXPECT_EQ(moved["message"]["text"], "Moved seed 1.");
    EXPECT_NE(opacity["seeds"][0]["opacity_map"], moved["seeds"][0]["opacity_map"]);
    EXPECT_NE(edited["seeds"][0]["colour_map"], opacity["seeds"][0]["colour_map"]);
    EXPECT_EQ(undone["scene"], opacity["scene"]) << undone["message"];
    EXPECT_EQ(redone["scene"], edited["scene"]) << redone["message"];
    for (const json* s : {&planted, &moved, &opacity, &edited, &undone, &redone}) {
        EXPECT_EQ((*s)["render"]["error"], "");
        EXPECT_EQ((*s)["render"]["shown_version"], (*s)["render"]["published_version"]);
        EXPECT_EQ((*s)["link"]["connected"], true);
    }
    // Undo and redo come back from the server as the pictures they restore.
    const auto view = rect_of(edited, "render");
    EXPECT_EQ(pixels_differing(dir + "/undone.png", dir + "/opacity.png", view), 0);
    EXPECT_EQ(pixels_differing(dir + "/redone.png", dir + "/edited.png", view), 0);
    EXPECT_GT(pixels_differing(dir + "/edited.png", dir + "/opacity.png", view), 0) << "the colour edit shows";

    // Saved while connected: the scene, and beside it the server it came from.
    const json after_save = read_json(dir + "/saved.json");
    ASSERT_TRUE(std::filesystem::exists(saved)) << after_save["message"];
    EXPECT_EQ(read_json(dir + "/connected.vseeds.explorer.json")["server"], address);
    EXPECT_EQ(after_save["unsaved"], false);
    ASSERT_TRUE(std::filesystem::exists(dir + "/connected.png")) << after_save["message"];
    // Frame times are kept, apart for frames drawn while a render was in flight (how many of
    // those there are depends on how fast the server answers, so only their sum is asserted).
    const json& times = r.state["frame_times"];
    EXPECT_GT(times["while_rendering"]["frames"].get<int>() + times["otherwise"]["frames"].get<int>(), 0) << times;

    // Opened here, with no server: the same picture in the render view (the seed's outline and
    // the slice plane too, since the session keeps the selection and the plane).
    const ExplorerRun local = run_explorer(dir, {saved, "--screenshot", dir + "/local.png"});
    ASSERT_EQ(local.exit_code, 0) << local.log;
    EXPECT_EQ(local.state["link"]["remote"], false);
    EXPECT_EQ(local.state["scene"], edited["scene"]);
    ASSERT_EQ(rect_of(local.state, "render"), view);
    EXPECT_EQ(pixels_differing(dir + "/local.png", dir + "/saved.png", view), 0);
    // And the picture the server sent is the one vseeds-render makes of the saved session.
    const std::string cli = dir + "/cli.png";
    ASSERT_EQ(std::system(("'" VSEEDS_RENDER_BINARY "' '" + saved + "' -o '" + cli + "' 2>/dev/null").c_str()), 0);
    EXPECT_LE(compare_images(read_image(dir + "/connected.png"), read_image(cli)).max_abs, kOneStep);
}

TEST(ExplorerRemoteSession, ASessionSavedWhileConnectedNamesItsServer) {
    const std::string dir = test_folder("remote_saved_path");
    const std::string volume = write_unoriented_nrrd(dir);
    ServerProcess server({volume, "--listen", "127.0.0.1:0"});
    ASSERT_TRUE(server.started()) << server.log();
    const std::string address = "127.0.0.1:" + std::to_string(server.port());
    const std::string saved = dir + "/ball.vseeds.json";
    json events = {{{"type", "wait_idle"}}};
    save_as(events, saved);
    settle_and_shoot(events, dir, "saved");
    const ExplorerRun r = run_explorer(dir, {"--connect", address}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    ASSERT_TRUE(std::filesystem::exists(saved)) << r.state["message"];
    const json scene = read_json(saved);
    EXPECT_EQ(scene["volume"]["path"], std::filesystem::absolute(volume).lexically_normal().string())
        << "the server's path of the volume";
    EXPECT_EQ(read_json(dir + "/ball.vseeds.explorer.json")["server"], address);

    // Connected again, the session opens on the server: nothing is read here.
    json reopen = {{{"type", "wait_idle"}}, {{"type", "drop"}, {"path", saved}}};
    settle_and_shoot(reopen, dir, "reopened");
    const ExplorerRun there = run_explorer(dir, {"--connect", address}, reopen);
    ASSERT_EQ(there.exit_code, 0) << there.log;
    EXPECT_EQ(there.state["link"]["remote"], true) << there.state["message"];
    EXPECT_NE(there.state["message"]["text"].get<std::string>().find("on the server at " + address), std::string::npos)
        << there.state["message"];
    EXPECT_EQ(there.state["open_path"], saved);
    EXPECT_EQ(there.state["render"]["error"], "");

    // Here, where the path exists, it opens locally.
    const ExplorerRun here = run_explorer(dir, {saved, "--screenshot", dir + "/here.png"});
    ASSERT_EQ(here.exit_code, 0) << here.log;
    EXPECT_EQ(here.state["link"]["remote"], false);
    EXPECT_EQ(here.state["message"]["error"], false) << here.state["message"];
    EXPECT_EQ(here.state["volume"]["dims"], json({16, 16, 16}));

    // Where it does not, the message says which server holds it.
    std::filesystem::rename(volume, dir + "/moved_away.nhdr");
    const ExplorerRun missing = run_explorer(dir, {saved, "--screenshot", dir + "/missing.png"});
    ASSERT_EQ(missing.exit_code, 0) << missing.log;
    const std::string said = missing.state["message"]["text"].get<std::string>();
    EXPECT_EQ(missing.state["message"]["error"], true);
    EXPECT_NE(said.find("top_down.nhdr"), std::string::npos) << said;
    EXPECT_NE(said.find("volume is held by the server at " + address + " and cannot be read here"),
              std::string::npos)
        << said;
    EXPECT_NE(said.find("vseeds --connect " + address), std::string::npos) << said;
}

}  // namespace
}  // namespace vs::testing
