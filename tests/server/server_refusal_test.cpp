// What the server refuses, and that it keeps serving afterwards: a second client, wrong
// tokens, frames that break the protocol, and a non-loopback address without a token.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

#include <sys/socket.h>

#include "app/server/server.h"
#include "server_process.h"
#include "server_test_helpers.h"

namespace vs::server_test {
namespace {

using nlohmann::json;
using server::Client;

std::vector<std::string> args(const std::vector<std::string>& extra, const std::string& listen = "127.0.0.1:0") {
    std::vector<std::string> a{write_scene_file(test_scene(), "refusal.vseeds.json"), "--listen", listen};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

// Why the server refuses a hello with `token` ("" when it welcomes it), asking again while
// it is busy with the previous refusal (which lets that client read its message first).
std::string refusal_of(int port, const std::string& token) {
    for (int attempt = 0; attempt < 200; ++attempt) {
        Client client("127.0.0.1", port);
        try {
            client.hello(token);
            return "";
        } catch (const server::ServerError& e) {
            if (std::string(e.what()) != server::kBusyMessage) return e.what();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return server::kBusyMessage;
}

// The client's next frame is an error containing `text`, and then the server closes.
void expect_error_then_close(Client& client, const std::string& text) {
    const server::Frame f = client.receive();
    EXPECT_EQ(f.header["type"], "error") << f.header.dump();
    EXPECT_NE(f.header.value("message", "").find(text), std::string::npos) << f.header.dump();
    EXPECT_THROW(client.receive(), server::ConnectionClosed);
}

// Whether a fresh client still gets a rendered picture.
bool server_still_renders(int port) {
    auto client = welcomed_client(port);
    return !client->wait_for(client->send_scene(test_scene())).done.is_null();
}

// A connection the server holds waiting for its hello (it says nothing until then). A server
// that has not yet finished with its previous client answers "busy": such a connection is
// dropped and another made, until one is held.
std::unique_ptr<Client> connection_awaiting_hello(int port) {
    for (int attempt = 0; attempt < 200; ++attempt) {
        auto client = std::make_unique<Client>("127.0.0.1", port);
        client->set_timeout(200);
        try {
            const server::Frame f = client->receive();
            EXPECT_EQ(f.header.value("message", ""), server::kBusyMessage) << f.header.dump();
        } catch (const server::FrameTimeout&) {
            client->set_timeout(10000);
            return client;
        } catch (const server::ConnectionClosed&) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ADD_FAILURE() << "the server stayed busy for 10 s";
    return std::make_unique<Client>("127.0.0.1", port);
}

void send_raw(Client& client, const std::string& bytes) {
    ASSERT_EQ(::send(client.fd(), bytes.data(), bytes.size(), MSG_NOSIGNAL), ssize_t(bytes.size()));
}

std::string prefixed(const std::string& header) {
    const auto n = std::uint32_t(header.size());
    return std::string{char(n), char(n >> 8), char(n >> 16), char(n >> 24)} + header;
}

TEST(ServerRefusal, SecondClientIsToldTheServerIsBusyAndTheFirstIsUndisturbed) {
    ServerProcess server(args({}));
    ASSERT_TRUE(server.started()) << server.log();
    auto first = welcomed_client(server.port());
    Client second("127.0.0.1", server.port());
    try {
        second.hello();
        ADD_FAILURE() << "the second client was welcomed";
    } catch (const server::ServerError& e) {
        EXPECT_STREQ(e.what(), server::kBusyMessage);
    }
    const server::RenderUpdate u = first->wait_for(first->send_scene(test_scene()));
    EXPECT_FALSE(u.done.is_null()) << u.error;
}

TEST(ServerRefusal, TokenIsCheckedInTheHello) {
    ServerProcess server(args({"--token", "s3cret"}));
    ASSERT_TRUE(server.started()) << server.log();
    for (const std::string token : {"wrong", ""}) {
        const std::string why = refusal_of(server.port(), token);
        EXPECT_NE(why.find("the token is wrong"), std::string::npos) << "token \"" << token << "\": " << why;
    }
    auto client = welcomed_client(server.port(), server::PixelFormat::float_rgb, "s3cret");
    EXPECT_FALSE(client->wait_for(client->send_scene(test_scene())).done.is_null());
}

TEST(ServerRefusal, OtherMachinesNeedAToken) {
    ServerProcess server({write_scene_file(test_scene(), "open.vseeds.json"), "--listen", "0.0.0.0:0"});
    EXPECT_FALSE(server.started());
    EXPECT_EQ(server.exit_code(), 1);
    EXPECT_NE(server.log().find("--token"), std::string::npos) << server.log();
}

TEST(ServerRefusal, BadListenAddressAndMissingFileAreNamed) {
    ServerProcess port(args({}, "127.0.0.1:99999"));
    EXPECT_EQ(port.exit_code(), 1);
    EXPECT_NE(port.log().find("99999"), std::string::npos) << port.log();
    ServerProcess file({"/nonexistent/scene.vseeds.json", "--listen", "127.0.0.1:0"});
    EXPECT_EQ(file.exit_code(), 1);
    EXPECT_NE(file.log().find("/nonexistent/scene.vseeds.json"), std::string::npos) << file.log();
}

TEST(ServerRefusal, FramesThatBreakTheProtocolCloseOnlyThatClient) {
    ServerProcess server(args({}));
    ASSERT_TRUE(server.started()) << server.log();
    {
        auto c = connection_awaiting_hello(server.port());
        send_raw(*c, std::string("\xff\xff\xff\x7f", 4));  // a 2 GiB header
        expect_error_then_close(*c, "over the limit");
    }
    {
        auto c = welcomed_client(server.port());
        send_raw(*c, prefixed("{not json"));
        expect_error_then_close(*c, "not valid JSON");
    }
    {
        auto c = welcomed_client(server.port());
        send_raw(*c, prefixed(R"({"type": "render_everything"})"));
        expect_error_then_close(*c, "unknown frame type");
    }
    {
        auto c = welcomed_client(server.port());
        send_raw(*c, prefixed(R"({"no_type": 1})"));
        expect_error_then_close(*c, "type");
    }
    {
        auto c = welcomed_client(server.port());
        send_raw(*c, prefixed(R"({"type": "edit", "set": {}, "payload_bytes": 3})") + "abc");
        expect_error_then_close(*c, "must carry no payload");
    }
    {
        auto c = connection_awaiting_hello(server.port());
        send_raw(*c, prefixed(R"({"type": "scene", "scene": {}})"));
        expect_error_then_close(*c, "hello");
    }
    {
        auto c = connection_awaiting_hello(server.port());
        send_raw(*c, prefixed(R"({"type": "hello", "protocol": 99})"));
        expect_error_then_close(*c, "protocol");
    }
    EXPECT_TRUE(server_still_renders(server.port()));
}

TEST(ServerRefusal, SigtermStopsTheServerWithAClientConnected) {
    auto server = std::make_unique<ServerProcess>(args({}));
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    server.reset();  // fails the test unless the server ends within 10 s of SIGTERM
    EXPECT_THROW(client->receive(), server::ConnectionClosed);
}

}  // namespace
}  // namespace vs::server_test
