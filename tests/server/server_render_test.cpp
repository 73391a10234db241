// The server's images against local renders of the same scenes: whole scenes, edits that
// re-composite, seed moves sent as overlays, newest-wins, bad edits, and caches kept across
// clients.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "server_process.h"
#include "server_test_helpers.h"

namespace vs::server_test {
namespace {

using nlohmann::json;
using server::Client;
using server::PixelFormat;

class ServerRender : public ServerTest {};

TEST_F(ServerRender, WelcomeDescribesTheVolumeAndTheScene) {
    auto client = std::make_unique<Client>("127.0.0.1", server_->port());
    const json welcome = client->hello();
    EXPECT_EQ(welcome["volume"]["dims"], json({64, 64, 64}));
    EXPECT_EQ(welcome["volume"]["spacing"], json({1.0, 1.0, 1.0}));
    EXPECT_EQ(welcome["volume"]["name"], "sphere");
    std::uint64_t voxels = 0;
    for (const json& bin : welcome["volume"]["histogram"]) voxels += bin.get<std::uint64_t>();
    EXPECT_EQ(voxels, 64u * 64u * 64u);
    const VolumePtr local = load_scene_volume(scene_from_json(test_scene()));
    EXPECT_EQ(welcome["volume"]["range"], json({local->range().min, local->range().max}));
    EXPECT_EQ(welcome["volume"]["histogram"], json(local->histogram()));
    EXPECT_EQ(welcome["scene"]["image"]["width"], 64);
    client->request_volume_info();
    const server::Frame info = client->receive();
    EXPECT_EQ(info.header["type"], "volume_info");
    EXPECT_EQ(info.header["volume"], welcome["volume"]);
}

TEST_F(ServerRender, FloatImageEqualsALocalRender) {
    auto client = welcomed_client(server_->port());
    const server::RenderUpdate u = client->wait_for(client->send_scene(test_scene()));
    ASSERT_TRUE(u.error.empty()) << u.error;
    EXPECT_EQ(u.done["path"], "fresh");
    EXPECT_EQ(u.done["stats"]["path"], "fresh");
    ASSERT_FALSE(u.images().empty());
    EXPECT_EQ(u.images().back()["stride"], 1);  // progressive levels end at full resolution
    const Image local = local_renders({test_scene()});
    ASSERT_EQ(client->image().width, local.width);
    EXPECT_EQ(compare_images(client->image(), local).max_abs, 0.0);
}

TEST_F(ServerRender, EmptyEditRendersTheServersOwnScene) {
    auto client = welcomed_client(server_->port());
    const server::RenderUpdate u = client->wait_for(client->send_edit(json::object()));
    ASSERT_FALSE(u.done.is_null()) << u.error;
    EXPECT_EQ(compare_images(client->image(), local_renders({test_scene()})).max_abs, 0.0);
}

TEST_F(ServerRender, Srgb8ImageIsWithinOneStepOfALocalRender) {
    auto client = welcomed_client(server_->port(), PixelFormat::srgb8);
    const server::RenderUpdate u = client->wait_for(client->send_scene(test_scene()));
    ASSERT_FALSE(u.done.is_null()) << u.error;
    EXPECT_EQ(u.images().back()["format"], "srgb8");
    const ImageError e = compare_images(client->image(), local_renders({test_scene()}));
    EXPECT_LE(e.max_abs, 0.5 / 255.0 + 1e-6);
    EXPECT_GT(e.max_abs, 0.0);  // it is the quantised image, not the float one
}

TEST_F(ServerRender, OpacityEditRecompositesAndSeedMoveSendsOnlyItsOverlay) {
    auto client = welcomed_client(server_->port());
    const json scene = test_scene();
    ASSERT_FALSE(client->wait_for(client->send_scene(scene)).done.is_null());

    const json opacity = {{"opacity_map.points", {{0, 0}, {0.2, 0.1}, {1, 0.9}}}};
    const server::RenderUpdate re = client->wait_for(client->send_edit(opacity));
    ASSERT_FALSE(re.done.is_null()) << re.error;
    EXPECT_EQ(re.done["path"], "recomposite");
    const json scene2 = edited(scene, opacity);
    EXPECT_EQ(compare_images(client->image(), local_renders({scene, scene2})).max_abs, 0.0);

    const json seed = {{"matte.seeds", {{{"position", {44, 32, 32}}, {"radius", 8}}}}};
    const server::RenderUpdate ov = client->wait_for(client->send_edit(seed));
    ASSERT_FALSE(ov.done.is_null()) << ov.error;
    EXPECT_EQ(ov.done["path"], "overlay");
    ASSERT_FALSE(ov.images().empty());
    for (const json& img : ov.images()) {
        const json r = img["rect"];
        const int area = (r[2].get<int>() - r[0].get<int>()) * (r[3].get<int>() - r[1].get<int>());
        EXPECT_LT(area, 64 * 64) << img.dump();
    }
    EXPECT_EQ(compare_images(client->image(), local_renders({scene, scene2, edited(scene2, seed)})).max_abs, 0.0);
}

TEST_F(ServerRender, BadEditIsRefusedByKeyAndTheNextGoodOneRenders) {
    auto client = welcomed_client(server_->port());
    const json scene = test_scene();
    ASSERT_FALSE(client->wait_for(client->send_scene(scene)).done.is_null());
    const server::RenderUpdate bad = client->wait_for(client->send_edit({{"lighting.depth_cue.k", 0}}));
    EXPECT_TRUE(bad.done.is_null());
    EXPECT_NE(bad.error.find("depth_cue.k"), std::string::npos) << bad.error;
    const server::RenderUpdate unknown = client->wait_for(client->send_edit({{"camera.zoom", 2}}));
    EXPECT_NE(unknown.error.find("camera.zoom"), std::string::npos) << unknown.error;
    const server::RenderUpdate volume = client->wait_for(client->send_edit({{"volume.phantom", "uniform"}}));
    EXPECT_NE(volume.error.find("volume"), std::string::npos) << volume.error;

    const json good = {{"camera.eye_dir", {1, 0, 0}}};
    const server::RenderUpdate u = client->wait_for(client->send_edit(good));
    ASSERT_FALSE(u.done.is_null()) << u.error;
    EXPECT_EQ(u.done["path"], "fresh");
    // The refused edits left no trace: the good one applies to the scene before them.
    EXPECT_EQ(compare_images(client->image(), local_renders({edited(scene, good)})).max_abs, 0.0);
}

TEST_F(ServerRender, NewestEditWins) {
    auto client = welcomed_client(server_->port());
    const json scene = test_scene();
    client->send_scene(edited(scene, {{"image.width", 256}, {"image.height", 256}}));
    client->send_edit({{"camera.eye_dir", {1, 0, 0}}});
    client->send_edit({{"camera.eye_dir", {0, 0, 1}}, {"camera.up", {0, 1, 0}}});
    const int last = client->send_edit({{"camera.eye_dir", {1, 1, 0}}});
    const server::RenderUpdate u = client->wait_for(last);
    ASSERT_FALSE(u.done.is_null()) << u.error;
    const json final_scene = edited(scene, {{"image.width", 256}, {"image.height", 256}, {"camera.eye_dir", {1, 1, 0}},
                                            {"camera.up", {0, 1, 0}}});
    EXPECT_EQ(client->image().width, 256);
    EXPECT_EQ(compare_images(client->image(), local_renders({final_scene})).max_abs, 0.0);
}

TEST_F(ServerRender, EditDuringARenderCancelsItAndTheNewestRenders) {
    auto client = welcomed_client(server_->port());
    const json scene = test_scene();
    ASSERT_FALSE(client->wait_for(client->send_scene(scene)).done.is_null());
    // The reference mode at 512^2 takes seconds: the next edit arrives while it runs.
    const int slow = client->send_edit({{"render.reference", true}, {"image.width", 512}, {"image.height", 512}});
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const json back = {{"render.reference", false}, {"image.width", 64}, {"image.height", 64},
                       {"opacity_map.points", {{0, 0}, {0.2, 0.1}, {1, 0.9}}}};
    const int fast = client->send_edit(back);
    const Overtaken o = wait_past(*client, slow, fast);
    ASSERT_TRUE(o.error.empty()) << o.error;
    EXPECT_EQ(o.fast_done["path"], "recomposite");  // the reference render left the samples cached
    EXPECT_TRUE(o.slow_cancelled);
    EXPECT_FALSE(o.slow_done);
    EXPECT_EQ(compare_images(client->image(), local_renders({scene, edited(scene, back)})).max_abs, 0.0);
}

TEST_F(ServerRender, ClientLeavingMidRenderCancelsItAndTheNextClientKeepsTheCaches) {
    const json scene = test_scene();
    {
        auto first = welcomed_client(server_->port());
        ASSERT_FALSE(first->wait_for(first->send_scene(scene)).done.is_null());
        // The reference mode at 512^2 takes seconds: long enough to leave in the middle.
        first->send_edit({{"render.reference", true}, {"image.width", 512}, {"image.height", 512}});
        std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the render has begun
    }
    EXPECT_TRUE(server_->log_shows("cancelled", 10000)) << server_->log();
    auto second = welcomed_client(server_->port());
    const json opacity = {{"opacity_map.points", {{0, 0}, {0.2, 0.1}, {1, 0.9}}}};
    const server::RenderUpdate u = second->wait_for(second->send_scene(edited(scene, opacity)));
    ASSERT_FALSE(u.done.is_null()) << u.error;
    EXPECT_EQ(u.done["path"], "recomposite");  // the first client's samples are still cached
    EXPECT_EQ(compare_images(second->image(), local_renders({scene, edited(scene, opacity)})).max_abs, 0.0);
}

}  // namespace
}  // namespace vs::server_test
