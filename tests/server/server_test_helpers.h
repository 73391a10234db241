// What the server tests share: a client that retries while the server is still busy with one
// that just left, and local renders to compare the wire's images with.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "server_process.h"
#include "ui/remote/client.h"
#include "core/render/renderer.h"

namespace vs::server_test {

// A client welcomed by the server on `port`, retrying for up to 10 s while the server says it
// is busy (a client that just left may still be leaving).
std::unique_ptr<server::Client> welcomed_client(int port, server::PixelFormat pixels = server::PixelFormat::float_rgb,
                                                const std::string& token = "");

// The server on test_scene() (written to scratch file `name`) on a free loopback port, with
// `extra` arguments; check started() (and show log()) before using it.
std::unique_ptr<ServerProcess> start_test_server(const std::string& name, const std::vector<std::string>& extra = {});

// A test with the server on test_scene() and, to compare with, the scene's volume loaded here.
class ServerTest : public ::testing::Test {
protected:
    void SetUp() override;  // a server that does not start fails the test, with its log
    std::unique_ptr<ServerProcess> server_;
    VolumePtr local_;
};

// Renders each scene in turn on one set of caches, as the server does; returns the last image.
Image local_renders(const std::vector<nlohmann::json>& scenes);
// The same, every render's result.
std::vector<RenderResult> local_render_results(const std::vector<nlohmann::json>& scenes);

// What became of the render of version `slow` that version `fast` overtook, read until `fast`'s
// done (or an error, which `error` holds).
struct Overtaken {
    bool slow_cancelled = false, slow_done = false;
    nlohmann::json fast_done;
    std::string error;
};
Overtaken wait_past(server::Client& client, int slow, int fast);

// The sphere phantom (1 at the centre, 0 at its surface) with an opaque shell just inside the
// surface, at side x side: rays stop there, so the first render never samples the core behind it.
nlohmann::json opaque_shell(bool complete_when_idle, int side = 64);
// The same with the shell nearly clear and the core shown: a reveal of what the shell hid.
nlohmann::json revealed(nlohmann::json scene);

// Frames until the `completed` of `version` (the idle completion's report); null, the test
// failed, on an error frame.
nlohmann::json wait_for_completed(server::Client& client, int version);

// `scene` with the "key.path": value overrides of `set` applied (scene_json's apply_overrides).
nlohmann::json edited(nlohmann::json scene, const nlohmann::json& set);

}  // namespace vs::server_test
