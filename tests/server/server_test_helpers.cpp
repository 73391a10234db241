// Clients and local reference renders for the server tests.
#include "server_test_helpers.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "app/server/server.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"

namespace vs::server_test {

std::unique_ptr<server::Client> welcomed_client(int port, server::PixelFormat pixels, const std::string& token) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    for (;;) {
        auto client = std::make_unique<server::Client>("127.0.0.1", port);
        try {
            client->hello(token, pixels);
            return client;
        } catch (const server::ServerError& e) {
            if (std::string(e.what()) != server::kBusyMessage || std::chrono::steady_clock::now() > deadline) throw;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

std::unique_ptr<ServerProcess> start_test_server(const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> args{write_scene_file(test_scene(), name), "--listen", "127.0.0.1:0"};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<ServerProcess>(args, launcher_from_environment());
}

void ServerTest::SetUp() {
    server_ = start_test_server(std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                ".vseeds.json");
    ASSERT_TRUE(server_->started()) << server_->log();
    local_ = load_scene_volume(scene_from_json(test_scene()));
}

std::vector<RenderResult> local_render_results(const std::vector<nlohmann::json>& scenes) {
    RenderCaches caches;
    CancelToken never;
    VolumePtr volume;
    std::vector<RenderResult> results;
    for (const nlohmann::json& j : scenes) {
        const Scene scene = scene_from_json(j);
        if (!volume) volume = load_scene_volume(scene);
        results.push_back(render(scene, volume, caches, never));
    }
    return results;
}

Image local_renders(const std::vector<nlohmann::json>& scenes) {
    std::vector<RenderResult> results = local_render_results(scenes);
    return results.empty() ? Image{} : std::move(results.back().image);
}

Overtaken wait_past(server::Client& client, int slow, int fast) {
    Overtaken o;
    for (;;) {
        const nlohmann::json h = client.receive().header;
        const std::string type = h.value("type", std::string());
        if (type == "error") {
            o.error = h.dump();
            return o;
        }
        const int v = h.value("version", -1);
        if (v == slow && type == "cancelled") o.slow_cancelled = true;
        if (v == slow && type == "done") o.slow_done = true;
        if (v == fast && type == "done") {
            o.fast_done = h;
            return o;
        }
    }
}

nlohmann::json wait_for_completed(server::Client& client, int version) {
    // A completion samples the whole view, which under a sanitizer or on a loaded machine takes
    // far longer than a frame is allowed to: the wait is long, the frames it reads are not.
    const int frame_timeout = client.timeout();
    client.set_timeout(std::max(frame_timeout, 180000));
    nlohmann::json found;
    for (;;) {
        const nlohmann::json h = client.receive().header;
        if (h["type"] == "completed" && h["version"] == version) {
            found = h;
            break;
        }
        if (h["type"] == "error") {
            ADD_FAILURE() << h.dump();
            break;
        }
    }
    client.set_timeout(frame_timeout);
    return found;
}

nlohmann::json opaque_shell(bool complete_when_idle, int side) {
    return edited(test_scene(), {{"matte.enabled", false},
                                 {"opacity_map.points", nlohmann::json::parse("[[-1,0],[0.05,0],[0.1,1],[0.3,1],[0.35,0],[1,0]]")},
                                 {"sampling.complete_when_idle", complete_when_idle},
                                 {"image.width", side},
                                 {"image.height", side}});
}

nlohmann::json revealed(nlohmann::json scene) {
    const char* clear_shell_shown_core = "[[-1,0],[0.05,0],[0.1,0.02],[0.3,0.02],[0.35,0],[0.7,0],[0.9,0.5],[1,0.5]]";
    return edited(std::move(scene), {{"opacity_map.points", nlohmann::json::parse(clear_shell_shown_core)}});
}

nlohmann::json edited(nlohmann::json scene, const nlohmann::json& set) {
    apply_overrides(scene, set);
    return scene;
}

}  // namespace vs::server_test
