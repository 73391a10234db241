// The done stats' stage-by-stage timing over a one-process server: present for every path, its
// bytes those received, its stages inside the server's time and that inside the round trip.
#include <gtest/gtest.h>

#include <chrono>

#include "server_test_helpers.h"
#include "timing_checks.h"

namespace vs::server_test {
namespace {

using nlohmann::json;
using server::PixelFormat;

class ServerTiming : public ServerTest {};

// Sends `set` as an edit (or `scene` whole when given) and checks the timing of its render.
json timed_render(server::Client& client, const json& set, const json& scene, const std::string& what) {
    const auto sent = std::chrono::steady_clock::now();
    const int version = scene.is_null() ? client.send_edit(set) : client.send_scene(scene);
    const server::RenderUpdate u = client.wait_for(version);
    const double round_trip_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count();
    EXPECT_TRUE(u.error.empty()) << what << ": " << u.error;
    if (u.done.is_null()) return json();
    expect_consistent_timing(u, client.take_receive_timing(version), round_trip_ms, 0, what);
    return u.done;
}

TEST_F(ServerTiming, EveryPathBreaksItsRenderDownStageByStage) {
    for (const PixelFormat pixels : {PixelFormat::srgb8, PixelFormat::float_rgb}) {
        auto client = welcomed_client(server_->port(), pixels);
        const std::string f = server::to_string(pixels);
        const json fresh = timed_render(*client, json(), test_scene(), f + " fresh");
        const json opacity =
            timed_render(*client, {{"opacity_map.points", {{0, 0}, {0.2, 0.1}, {1, 0.9}}}}, json(), f + " opacity");
        const json moved =
            timed_render(*client, {{"matte.seeds", {{{"position", {40, 30, 32}}, {"radius", 8}}}}}, json(), f + " seed");
        const json same = timed_render(*client, json::object(), json(), f + " unchanged");
        ASSERT_FALSE(fresh.is_null() || opacity.is_null() || moved.is_null() || same.is_null());
        EXPECT_EQ(opacity["path"], "recomposite");
        EXPECT_EQ(moved["path"], "overlay");
        EXPECT_EQ(same["path"], "unchanged");
        // An unchanged picture sends nothing; an overlay sends less than the fresh image did.
        EXPECT_EQ(same["stats"]["timing"]["payload_bytes"], 0);
        EXPECT_EQ(same["stats"]["timing"]["patches"], 0);
        EXPECT_LT(moved["stats"]["timing"]["raw_bytes"].get<std::uint64_t>(),
                  fresh["stats"]["timing"]["raw_bytes"].get<std::uint64_t>());
        // Raw bytes are the rectangles' pixels at the format's width: f32 is four times srgb8.
        const std::uint64_t per_pixel = pixels == PixelFormat::srgb8 ? 3 : 12;
        EXPECT_EQ(fresh["stats"]["timing"]["raw_bytes"].get<std::uint64_t>() % per_pixel, 0u);
        client->bye();
    }
}

}  // namespace
}  // namespace vs::server_test
