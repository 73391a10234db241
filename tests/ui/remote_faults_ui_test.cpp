// The explorer when its server dies under Xvfb: killed in the middle of a render, the explorer
// keeps running with its session (seeds, maps, camera) and says so; once the server is back on
// the same port, Reconnect sends the session again and the picture is the one a local open of
// that session shows. The replay waits on files the test writes (wait_file) to stay in step.
// A server busy with another client is refused with its reason.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "ui/remote/client.h"
#include "remote_ui_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;
using server_test::ServerProcess;

bool appears(const std::string& path, const std::atomic<bool>& stop) {
    while (!std::filesystem::exists(path))
        if (stop) return false;
        else std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return true;
}

// The server's scene renders in reference mode (seconds at this size): a kill lands mid-render.
std::string write_slow_scene(const std::string& dir) {
    const std::string path = dir + "/slow.vseeds.json";
    write_small_scene(path, 0.2, false);
    json scene = read_json(path);
    scene["render"]["reference"] = true;
    std::ofstream(path) << scene.dump(2);
    return path;
}

// Plants a seed, edits its opacity map and, with that render in flight, writes DIR/editing.json
// (the test then kills the server); waits for the drop and writes DIR/dropped.{png,json}.
json edit_until_dropped(const json& layout, const std::string& dir) {
    json events = {{{"type", "wait_idle"}}};
    click(events, centre_of(layout, "slicer"));
    events.push_back({{"type", "wait"}, {"frames", 3}});
    events.push_back({{"type", "wait_idle"}});
    const auto m = rect_of(layout, "opacity_map");
    click(events, {m[0] + 0.5f * (m[2] - m[0]), m[1] + 40.0f});
    events.push_back({{"type", "state"}, {"path", dir + "/editing.json"}});
    settle_and_shoot(events, dir, "dropped");
    return events;
}

// Runs the explorer on `events` while a thread kills the server once DIR/editing.json appears
// and, with `restart`, starts it again on the same port once DIR/dropped.json appears, then
// writes DIR/restarted.
ExplorerRun run_with_faults(const std::string& dir, const std::string& scene, std::unique_ptr<ServerProcess>& server,
                            const json& events, bool restart) {
    const int port = server->port();
    std::atomic<bool> stop = false;
    std::thread faults([&] {
        if (!appears(dir + "/editing.json", stop)) return;
        server->kill();
        if (!restart || !appears(dir + "/dropped.json", stop)) return;
        server = std::make_unique<ServerProcess>(
            std::vector<std::string>{scene, "--listen", "127.0.0.1:" + std::to_string(port)});
        std::ofstream(dir + "/restarted") << "up";
    });
    const ExplorerRun r = run_explorer(dir, {"--connect", "127.0.0.1:" + std::to_string(port)}, events);
    stop = true;
    faults.join();
    return r;
}

TEST(ExplorerRemoteFaults, AServerKilledMidRenderLeavesTheSessionAndReconnectSendsItAgain) {
    const std::string dir = test_folder("remote_faults");
    const std::string scene = write_slow_scene(dir);
    auto server = std::make_unique<ServerProcess>(std::vector<std::string>{scene, "--listen", "127.0.0.1:0"});
    ASSERT_TRUE(server->started()) << server->log();
    const int port = server->port();
    const std::string address = "127.0.0.1:" + std::to_string(port);
    const ExplorerRun first = run_explorer(dir, {"--connect", address, "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(first.exit_code, 0) << first.log;

    // Once to find the Reconnect button, which the drop's window places by its words.
    const ExplorerRun found = run_with_faults(dir, scene, server, edit_until_dropped(first.state, dir), false);
    ASSERT_EQ(found.exit_code, 0) << found.log;
    const json to_find = read_json(dir + "/dropped.json");
    ASSERT_TRUE(to_find["rects"].contains("reconnect")) << to_find["message"];
    const std::array<float, 2> reconnect = centre_of(to_find, "reconnect");

    for (const char* f : {"/editing.json", "/dropped.json", "/dropped.png"}) std::filesystem::remove(dir + f);
    server = std::make_unique<ServerProcess>(std::vector<std::string>{scene, "--listen", address});
    ASSERT_TRUE(server->started()) << server->log();
    json events = edit_until_dropped(first.state, dir);
    events.push_back({{"type", "wait_file"}, {"path", dir + "/restarted"}});
    click(events, reconnect);
    settle_and_shoot(events, dir, "reconnected");
    const ExplorerRun r = run_with_faults(dir, scene, server, events, true);
    ASSERT_EQ(r.exit_code, 0) << r.log;

    const json editing = read_json(dir + "/editing.json"), dropped = read_json(dir + "/dropped.json");
    ASSERT_EQ(editing["seeds"].size(), 1u) << editing["message"];
    EXPECT_LT(editing["render"]["shown_version"], editing["render"]["published_version"]) << "the edit was rendering";
    EXPECT_EQ(dropped["link"]["connected"], false);
    EXPECT_NE(dropped["link"]["problem"].get<std::string>().find(address), std::string::npos) << dropped["link"];
    EXPECT_EQ(dropped["message"]["error"], true);
    EXPECT_NE(dropped["message"]["text"].get<std::string>().find("The session stays here"), std::string::npos)
        << dropped["message"];
    EXPECT_EQ(dropped["scene"], editing["scene"]) << "seeds, maps and camera are kept";

    const json& back = r.state;
    EXPECT_EQ(back["link"]["connected"], true) << back["link"];
    EXPECT_NE(back["message"]["text"].get<std::string>().find("Reconnected to " + address), std::string::npos)
        << back["message"];
    EXPECT_EQ(back["scene"], editing["scene"]) << "the session, sent again";
    EXPECT_EQ(back["render"]["error"], "");
    EXPECT_EQ(back["render"]["shown_version"], back["render"]["published_version"]);
    EXPECT_TRUE(server->log_shows("client welcomed", 1000)) << "the restarted server got the session";

    // Its picture is the session's: as a local open of the same scene shows it.
    const RegionDiff d = against_local_open(dir, "session", back, dir + "/reconnected.png");
    EXPECT_EQ(d.total, 0) << d.outside << " of them outside the seed's outline";
}

TEST(ExplorerRemoteFaults, ABusyServerIsShownWithItsReason) {
    const std::string dir = test_folder("remote_busy");
    write_small_scene(dir + "/small.vseeds.json", 0.2, false);
    ServerProcess server({dir + "/small.vseeds.json", "--listen", "127.0.0.1:0"});
    ASSERT_TRUE(server.started()) << server.log();
    server::Client other("127.0.0.1", server.port());
    other.hello();
    const ExplorerRun r = run_explorer(dir, {"--connect", "127.0.0.1:" + std::to_string(server.port()), "--screenshot",
                                             dir + "/busy.png"});
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["link"]["connected"], false);
    EXPECT_NE(r.state["link"]["problem"].get<std::string>().find("busy with another client"), std::string::npos)
        << r.state["link"];
    EXPECT_EQ(r.state["message"]["error"], true);
    EXPECT_NE(r.state["message"]["text"].get<std::string>().find("busy"), std::string::npos) << r.state["message"];
}

}  // namespace
}  // namespace vs::testing
