// The remote worker when the connection fails: a server killed in the middle of a render is
// reported as a drop (no crash, nothing left busy); after a restart on the same port, a
// reconnect re-sends the scene and the picture comes back the same; a wrong token and a busy
// server are reported with the server's reason; nothing listening, and a program that is not a
// server, are reported too.
#include <thread>

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "remote_test_helpers.h"
#include "server_process.h"
#include "server_test_helpers.h"
#include "worker_test_helpers.h"
#include "ui/session/render_worker.h"

namespace vs::remote_test {
namespace {

using nlohmann::json;

TEST(RemoteLink, AServerKilledMidRenderIsADropAndAReconnectBringsThePictureBack) {
    const std::string file = write_scene_file(test_scene(), "link.vseeds.json");
    auto server = std::make_unique<ServerProcess>(std::vector<std::string>{file, "--listen", "127.0.0.1:0"});
    ASSERT_TRUE(server->started()) << server->log();
    const int port = server->port();
    ui::RemoteWorker remote({"127.0.0.1", port, ""});
    // The reference mode at 512^2 takes seconds: the server is killed while it renders.
    const json slow = edited(test_scene(), {{"render.reference", true}, {"image.width", 512}, {"image.height", 512}});
    remote.submit(request_from(slow, 1));
    ASSERT_TRUE(wait_until([&] { return remote.busy() && remote.link().connected; }));
    ASSERT_TRUE(server->log_shows("client welcomed", 10000));
    server->kill();
    ASSERT_TRUE(wait_until([&] { return !remote.link().connected && !remote.connecting(); }));
    const ui::WorkerLink lost = remote.link();
    EXPECT_NE(lost.problem.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << lost.problem;
    EXPECT_FALSE(remote.busy());
    EXPECT_TRUE(wait_until([&] {
        while (remote.take()) {
        }
        return remote.idle();
    }));

    // The UI's scene is unchanged; the user (or a test) asks for the picture again.
    const json scene = test_scene();
    remote.submit(request_from(scene, 2));
    server = std::make_unique<ServerProcess>(std::vector<std::string>{file, "--listen", "127.0.0.1:" + std::to_string(port)});
    ASSERT_TRUE(server->started()) << server->log();
    remote.reconnect();
    Image texture;
    std::optional<ui::RenderUpdate> done;
    ASSERT_TRUE(wait_until([&] {
        while (auto u = remote.take()) {
            vs::testing::apply(texture, *u);
            if (u->finished && u->version == 2) done = *u;
        }
        return done.has_value();
    })) << remote.link().problem;
    EXPECT_EQ(remote.connections(), 2);
    EXPECT_TRUE(remote.link().connected);
    EXPECT_TRUE(remote.link().problem.empty());
    ui::RenderWorker local;
    const WorkerRun l = run_requests(local, {request_from(scene, 1, load_scene_volume(scene_from_json(scene)))});
    EXPECT_LE(compare_images(texture, l.texture).max_abs, 1.0f / 255.0f + 1e-6f);
}

TEST(RemoteLink, TheNewestSceneIsResentOnReconnect) {
    const std::string file = write_scene_file(test_scene(), "resend.vseeds.json");
    auto server = std::make_unique<ServerProcess>(std::vector<std::string>{file, "--listen", "127.0.0.1:0"});
    ASSERT_TRUE(server->started());
    const int port = server->port();
    ui::RemoteWorker remote({"127.0.0.1", port, ""});
    const json turned = edited(test_scene(), {{"camera.eye_dir", {1, 0, 0}}});
    WorkerRun first = run_requests(remote, {request_from(turned, 7)});
    ASSERT_EQ(first.finished.size(), 1u);
    server.reset();  // SIGTERM: the server goes away between renders
    ASSERT_TRUE(wait_until([&] { return !remote.link().connected && !remote.connecting(); }));
    server = std::make_unique<ServerProcess>(std::vector<std::string>{file, "--listen", "127.0.0.1:" + std::to_string(port)});
    ASSERT_TRUE(server->started());
    remote.reconnect();
    std::optional<ui::RenderUpdate> again;
    Image texture;
    ASSERT_TRUE(wait_until([&] {
        while (auto u = remote.take()) {
            vs::testing::apply(texture, *u);
            if (u->finished) again = *u;
        }
        return again.has_value();
    })) << remote.link().problem;
    EXPECT_EQ(again->version, 7u);  // nothing new was submitted: the newest went again
    EXPECT_EQ(again->stats.path, RenderPath::fresh);  // a new server has no caches
    EXPECT_EQ(compare_images(texture, first.texture).max_abs, 0.0);
}

TEST(RemoteLink, AWrongTokenIsRefusedWithTheServersReason) {
    ServerProcess server({write_scene_file(test_scene(), "token.vseeds.json"), "--listen", "127.0.0.1:0", "--token", "s3cret"});
    ASSERT_TRUE(server.started());
    ui::RemoteWorker wrong({"127.0.0.1", server.port(), "guess"});
    ASSERT_TRUE(wait_until([&] { return !wrong.connecting(); }));
    EXPECT_FALSE(wrong.link().connected);
    EXPECT_NE(wrong.link().problem.find("token is wrong"), std::string::npos) << wrong.link().problem;
    EXPECT_TRUE(wrong.idle());
    ui::RemoteWorker right({"127.0.0.1", server.port(), "s3cret"});
    ASSERT_TRUE(wait_until([&] { return !right.connecting(); }));
    EXPECT_TRUE(right.link().connected) << right.link().problem;
}

TEST(RemoteLink, ABusyServerAndNoServerAreReported) {
    ServerProcess server({write_scene_file(test_scene(), "busy.vseeds.json"), "--listen", "127.0.0.1:0"});
    ASSERT_TRUE(server.started());
    ui::RemoteWorker first({"127.0.0.1", server.port(), ""});
    ASSERT_TRUE(wait_until([&] { return first.link().connected; }));
    ui::RemoteWorker second({"127.0.0.1", server.port(), ""});
    ASSERT_TRUE(wait_until([&] { return !second.connecting(); }, std::chrono::seconds(30)));
    EXPECT_NE(second.link().problem.find("busy"), std::string::npos) << second.link().problem;
    EXPECT_TRUE(first.link().connected);

    std::string problem;
    ASSERT_TRUE(ui::parse_remote_target("127.0.0.1:1", problem));
    ui::RemoteWorker nobody(*ui::parse_remote_target("127.0.0.1:1", problem));
    ASSERT_TRUE(wait_until([&] { return !nobody.connecting(); }));
    EXPECT_NE(nobody.link().problem.find("cannot connect to 127.0.0.1:1"), std::string::npos) << nobody.link().problem;
    EXPECT_FALSE(ui::parse_remote_target("localhost", problem));
    EXPECT_NE(problem.find("HOST:PORT"), std::string::npos);
    EXPECT_FALSE(ui::parse_remote_target("localhost:70000", problem));
    EXPECT_NE(problem.find("port"), std::string::npos);
}

// A port where a web server answers: its "HTTP/1.1 400" is no frame, and the worker says that
// the program there is not a vseeds-server rather than only that a header is too long.
TEST(RemoteLink, AProgramThatIsNotAServerIsNamedSo) {
    const int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    ASSERT_GE(listener, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof sa;
    ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0);
    ASSERT_EQ(::listen(listener, 1), 0);
    ASSERT_EQ(::getsockname(listener, reinterpret_cast<sockaddr*>(&sa), &length), 0);
    std::thread web([listener] {
        const int fd = ::accept(listener, nullptr, nullptr);
        if (fd < 0) return;
        char hello[256];
        [[maybe_unused]] const ssize_t got = ::recv(fd, hello, sizeof hello, 0);
        const char answer[] = "HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n";
        [[maybe_unused]] const ssize_t put = ::send(fd, answer, sizeof answer - 1, MSG_NOSIGNAL);
        ::close(fd);
    });
    ui::RemoteWorker remote({"127.0.0.1", int(ntohs(sa.sin_port)), ""});
    const bool ended = wait_until([&] { return !remote.connecting(); });
    web.join();
    ::close(listener);
    ASSERT_TRUE(ended);
    EXPECT_FALSE(remote.link().connected);
    EXPECT_NE(remote.link().problem.find("not a vseeds-server"), std::string::npos) << remote.link().problem;
}

}  // namespace
}  // namespace vs::remote_test
