// Protocol 2's questions against the same questions asked of a local volume: slices, probes,
// picks on the session's current scene and the volume's facts; bad questions are refused by
// id and the session goes on; a protocol 1 hello is still welcome.
#include <gtest/gtest.h>

#include "core/render/picking.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/view/camera.h"
#include "server_process.h"
#include "server_test_helpers.h"
#include "ui/remote/query_messages.h"
#include "ui/session/volume_facts.h"

namespace vs::server_test {
namespace {

using nlohmann::json;
using server::Client;

class ServerQuery : public ServerTest {};

SlicePlane oblique_plane() {
    SlicePlane p;
    p.centre = {30.0, 33.0, 29.5};
    p.normal = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
    p.u = glm::normalize(glm::cross(glm::dvec3(0.0, 0.0, 1.0), p.normal));
    p.v = glm::cross(p.normal, p.u);
    p.height = 70.0;
    return orthonormalised(p);
}

TEST_F(ServerQuery, AnObliqueSliceEqualsTheLocalOne) {
    auto client = welcomed_client(server_->port());
    const server::SliceRequest request{oblique_plane(), 47, 31};
    const server::Frame f = client->wait_for_answer(client->ask("slice", server::slice_request_json(request)));
    ASSERT_EQ(f.header["type"], "slice");
    const SliceImage remote = server::decode_slice(f.header, f.payload);
    const SliceImage local = sample_slice(*local_, request.plane, request.width, request.height);
    ASSERT_EQ(remote.width, 47);
    ASSERT_EQ(remote.height, 31);
    EXPECT_EQ(remote.value, local.value);
    EXPECT_EQ(remote.inside, local.inside);
    float inside = 0.0f;
    for (float x : remote.inside) inside += x;
    EXPECT_GT(inside, 0.0f);  // the plane crosses the data box
    EXPECT_LT(inside, float(remote.inside.size()));
}

TEST_F(ServerQuery, ProbesEqualTheLocalOnesInsideAndOutside) {
    auto client = welcomed_client(server_->port());
    for (const glm::dvec3 p : {glm::dvec3(31.2, 30.7, 33.9), glm::dvec3(5.0, 60.0, 12.0), glm::dvec3(-40.0, 0.0, 0.0)}) {
        const server::Frame f = client->wait_for_answer(client->ask("probe", server::probe_request_json(p)));
        const ProbeSample remote = server::parse_probe_answer(f.header);
        const ProbeSample local = probe_voxel(*local_, p);
        EXPECT_EQ(remote.inside, local.inside);
        EXPECT_EQ(remote.voxel, local.voxel);
        EXPECT_EQ(remote.value, local.value);
        EXPECT_EQ(remote.world, local.world);
    }
}

TEST_F(ServerQuery, PicksUseTheSessionsCurrentScene) {
    auto client = welcomed_client(server_->port());
    // The scene sent last turns the camera: the pick must see it, even before its render ends.
    json turned = edited(test_scene(), {{"camera.eye_dir", {1, 0, 0}}});
    client->send_scene(turned);
    const server::PickRequest centre{32.0, 32.0, true, 0.5, 0.02, 0.5};
    const server::PickRequest corner{1.0, 1.0, false, 0.5, 0.02, 0.5};
    const Scene scene = scene_from_json(turned);
    for (const server::PickRequest& r : {centre, corner}) {
        const server::Frame f = client->wait_for_answer(client->ask("pick", server::pick_request_json(r)));
        EXPECT_EQ(f.header["version"], 1);
        const auto remote = server::parse_pick_answer(f.header);
        const auto local = r.displayed ? pick_displayed_surface(scene, local_, r.x, r.y, r.fraction, r.min_alpha)
                                       : pick_surface(scene, local_, r.x, r.y, r.threshold);
        ASSERT_EQ(remote.has_value(), local.has_value());
        if (local) {
            EXPECT_EQ(*remote, *local);
        }
    }
    const auto hit = server::parse_pick_answer(
        client->wait_for_answer(client->ask("pick", server::pick_request_json(centre))).header);
    EXPECT_TRUE(hit.has_value());  // the sphere fills the middle of the view
}

TEST_F(ServerQuery, FocusMapsEqualTheLocalOnes) {
    auto client = welcomed_client(server_->port());
    for (const server::FocusRequest& r : {server::FocusRequest{{30.5, 33.0, 28.0}, 8.0, 0},
                                          server::FocusRequest{{10.0, 50.0, 40.0}, 0.0, 3}}) {
        const server::Frame f = client->wait_for_answer(client->ask("focus_maps", server::focus_request_json(r)));
        const FocusMaps remote = server::parse_focus_answer(f.header, test_scene());
        const FocusMaps local = seed_focus_maps(*local_, r.position, r.radius, r.seed_index);
        EXPECT_EQ(remote.opacity, local.opacity);
        EXPECT_EQ(remote.colour, local.colour);
        EXPECT_EQ(remote.centre, local.centre);
    }
}

TEST_F(ServerQuery, TheFactsAreTheInformationPanesOwn) {
    auto client = welcomed_client(server_->port());
    const server::Frame f = client->wait_for_answer(client->ask("volume_facts"));
    const server::VolumeDescription d = server::parse_description(f.header["volume"]);
    ui::VolumeFactsCache cache;
    const ui::VolumeFacts& facts = cache.of(*local_, UnitsSetting::automatic);
    EXPECT_EQ(d.name, "sphere");
    EXPECT_EQ(d.dims, glm::ivec3(64));
    EXPECT_EQ(d.spacing, glm::dvec3(1.0));
    EXPECT_EQ(d.space, local_->physical_space());
    EXPECT_EQ(d.range, local_->range());
    EXPECT_EQ(d.p1, facts.p1);
    EXPECT_EQ(d.p50, facts.p50);
    EXPECT_EQ(d.p99, facts.p99);
    EXPECT_EQ(d.bytes, facts.bytes);
    EXPECT_EQ(d.units, value_units_name(facts.units));
    EXPECT_EQ(d.units_why, facts.decision.why);
}

TEST_F(ServerQuery, ABadQuestionIsRefusedByIdAndTheSessionGoesOn) {
    auto client = welcomed_client(server_->port());
    json bad = server::slice_request_json({oblique_plane(), 16, 16});
    bad["width"] = 0;
    try {
        client->wait_for_answer(client->ask("slice", bad));
        FAIL() << "a slice 0 pixels wide was answered";
    } catch (const server::ServerError& e) {
        EXPECT_NE(std::string(e.what()).find("\"width\""), std::string::npos) << e.what();
    }
    try {
        client->wait_for_answer(client->ask("probe", {{"world", {1, 2}}}));
        FAIL() << "a probe at a two-component point was answered";
    } catch (const server::ServerError& e) {
        EXPECT_NE(std::string(e.what()).find("\"world\""), std::string::npos) << e.what();
    }
    const server::Frame f = client->wait_for_answer(client->ask("probe", server::probe_request_json({32, 32, 32})));
    EXPECT_TRUE(server::parse_probe_answer(f.header).inside);
}

TEST_F(ServerQuery, AProtocolOneHelloIsStillWelcome) {
    Client client("127.0.0.1", server_->port());
    server::write_frame(client.fd(), {{"type", "hello"}, {"protocol", 1}, {"pixels", "f32"}});
    const server::Frame f = client.receive();
    ASSERT_EQ(f.header["type"], "welcome") << f.header.dump();
    EXPECT_EQ(f.header["protocol"], 1);
    const server::RenderUpdate u = client.wait_for(client.send_scene(test_scene()));
    EXPECT_EQ(u.done["path"], "fresh");
}

}  // namespace
}  // namespace vs::server_test
