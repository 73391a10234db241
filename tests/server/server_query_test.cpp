// Protocol 2's questions against the same questions asked of a local volume: slices, probes,
// picks on the session's current scene and the volume's facts; bad questions are refused by
// id and the session goes on; a protocol 1 hello is still welcome. With VSEEDS_MPI_NP set the
// server runs under mpirun (label mpi): at 2 ranks the 64^3 volume (63 cells a side) is split at
// x = 31, so the slices, probes and pick rays below cross and touch the ranks' boundary, and the answers must still be the local ones.
#include <gtest/gtest.h>

#include "core/render/picking.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/view/camera.h"
#include "server_process.h"
#include "server_test_helpers.h"
#include "ui/remote/query_messages.h"
#include "core/volume/value_stats.h"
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

// The server's slice of `request` equals the local one, value for value; returns how many
// pixels lie inside the data box.
float expect_slice_as_local(Client& client, const Volume& local, const server::SliceRequest& request) {
    const server::Frame f = client.wait_for_answer(client.ask("slice", server::slice_request_json(request)));
    EXPECT_EQ(f.header["type"], "slice");
    const SliceImage remote = server::decode_slice(f.header, f.payload);
    const SliceImage mine = sample_slice(local, request.plane, request.width, request.height);
    EXPECT_EQ(remote.width, request.width);
    EXPECT_EQ(remote.height, request.height);
    EXPECT_EQ(remote.value, mine.value);
    EXPECT_EQ(remote.inside, mine.inside);
    float inside = 0.0f;
    for (float x : remote.inside) inside += x;
    return inside;
}

void expect_probe_as_local(Client& client, const Volume& local, glm::dvec3 p) {
    const server::Frame f = client.wait_for_answer(client.ask("probe", server::probe_request_json(p)));
    const ProbeSample remote = server::parse_probe_answer(f.header);
    const ProbeSample mine = probe_voxel(local, p);
    EXPECT_EQ(remote.inside, mine.inside) << p.x << " " << p.y << " " << p.z;
    EXPECT_EQ(remote.voxel, mine.voxel);
    EXPECT_EQ(remote.value, mine.value);
    EXPECT_EQ(remote.world, mine.world);
}

// The server's pick in its current scene (`scene`, version `version`) equals the local one;
// returns whether it hit.
bool expect_pick_as_local(Client& client, const Scene& scene, const VolumePtr& local, const server::PickRequest& r,
                          int version) {
    const server::Frame f = client.wait_for_answer(client.ask("pick", server::pick_request_json(r)));
    EXPECT_EQ(f.header["version"], version);
    const auto remote = server::parse_pick_answer(f.header);
    const auto mine = r.displayed ? pick_displayed_surface(scene, local, r.x, r.y, r.fraction, r.min_alpha)
                                  : pick_surface(scene, local, r.x, r.y, r.threshold);
    EXPECT_EQ(remote.has_value(), mine.has_value()) << "pick at " << r.x << ", " << r.y;
    if (remote && mine) {
        EXPECT_EQ(*remote, *mine) << "pick at " << r.x << ", " << r.y;
    }
    return remote.has_value();
}

void expect_focus_as_local(Client& client, const Volume& local, const server::FocusRequest& r, const json& scene) {
    const server::Frame f = client.wait_for_answer(client.ask("focus_maps", server::focus_request_json(r)));
    const FocusMaps remote = server::parse_focus_answer(f.header, scene);
    const FocusMaps mine = seed_focus_maps(local, r.position, r.radius, r.seed_index);
    EXPECT_EQ(remote.opacity, mine.opacity);
    EXPECT_EQ(remote.colour, mine.colour);
    EXPECT_EQ(remote.centre, mine.centre);
}

void expect_facts_as_local(Client& client, const Volume& local) {
    const server::Frame f = client.wait_for_answer(client.ask("volume_facts"));
    const server::VolumeDescription d = server::parse_description(f.header["volume"]);
    ui::VolumeFactsCache cache;
    const ui::VolumeFacts& facts = cache.of(local, UnitsSetting::automatic);
    EXPECT_EQ(d.name, local.name());
    EXPECT_EQ(d.dims, local.dims());
    EXPECT_EQ(d.spacing, local.spacing());
    EXPECT_EQ(d.space, local.physical_space());
    EXPECT_EQ(d.source_type, scalar_type_name(local.source_type()));
    EXPECT_EQ(d.modality, local.modality());
    EXPECT_EQ(d.frames, local.frame_count());
    EXPECT_EQ(d.range, local.range());
    EXPECT_EQ(d.p1, facts.p1);
    EXPECT_EQ(d.p50, facts.p50);
    EXPECT_EQ(d.p99, facts.p99);
    EXPECT_EQ(d.bytes, facts.bytes);
    EXPECT_EQ(d.units, value_units_name(facts.units));
    EXPECT_EQ(d.units_why, facts.decision.why);
    EXPECT_EQ(d.calibration, local.value_calibration());
    EXPECT_EQ(d.fine_histogram, local.histogram(kStatsBins));
}

// A plane facing along x through world x = `x` (the ranks' boundary of the 64^3 volume at 31,
// its far face at 63).
SlicePlane plane_across_x(double x, double height) {
    SlicePlane p;
    p.centre = {x, 31.5, 31.5};
    p.normal = {1.0, 0.0, 0.0};
    p.u = {0.0, 1.0, 0.0};
    p.v = glm::cross(p.u, p.normal);
    p.height = height;
    return p;
}

TEST_F(ServerQuery, AnObliqueSliceEqualsTheLocalOne) {
    auto client = welcomed_client(server_->port());
    const float inside = expect_slice_as_local(*client, *local_, {oblique_plane(), 47, 31});
    EXPECT_GT(inside, 0.0f);  // the plane crosses the data box
    EXPECT_LT(inside, 47.0f * 31.0f);
}

TEST_F(ServerQuery, SlicesOnTheSplitPlaneAndTheFarFacesEqualTheLocalOnes) {
    auto client = welcomed_client(server_->port());
    // 63 world units high over 64 pixels: pixel centres fall on and between voxel centres; the
    // planes at 0 and 63 lie on the grid's faces, so every point of them must be inside.
    for (const double x : {0.0, 31.0, 31.5, 32.0, 63.0}) {
        const float inside = expect_slice_as_local(*client, *local_, {plane_across_x(x, 63.0), 64, 64});
        EXPECT_EQ(inside, 64.0f * 64.0f) << "plane at x = " << x;
    }
}

TEST_F(ServerQuery, ProbesEqualTheLocalOnesInsideAndOutside) {
    auto client = welcomed_client(server_->port());
    for (const glm::dvec3 p : {glm::dvec3(31.2, 30.7, 33.9), glm::dvec3(5.0, 60.0, 12.0), glm::dvec3(-40.0, 0.0, 0.0),
                               glm::dvec3(31.5, 32.0, 32.0), glm::dvec3(31.0, 32.0, 32.0), glm::dvec3(30.5, 20.0, 40.0),
                               glm::dvec3(30.49, 20.0, 40.0), glm::dvec3(32.0, 32.0, 32.0),
                               glm::dvec3(63.0, 63.0, 63.0), glm::dvec3(63.4, 0.0, 31.0), glm::dvec3(63.6, 0.0, 31.0)})
        expect_probe_as_local(*client, *local_, p);
}

TEST_F(ServerQuery, PicksUseTheSessionsCurrentScene) {
    auto client = welcomed_client(server_->port());
    // The scene sent last turns the camera: the pick must see it, even before its render ends.
    // Its rays run along x, across the ranks' boundary.
    json turned = edited(test_scene(), {{"camera.eye_dir", {1, 0, 0}}});
    client->send_scene(turned);
    const Scene scene = scene_from_json(turned);
    const server::PickRequest centre{32.0, 32.0, true, 0.5, 0.02, 0.5};
    EXPECT_TRUE(expect_pick_as_local(*client, scene, local_, centre, 1));  // the sphere fills the middle
    expect_pick_as_local(*client, scene, local_, {1.0, 1.0, false, 0.5, 0.02, 0.5}, 1);
    for (const double x : {20.5, 32.0, 40.25})
        for (const bool displayed : {true, false})
            expect_pick_as_local(*client, scene, local_, {x, 27.0, displayed, 0.5, 0.02, 0.3}, 1);
}

TEST_F(ServerQuery, PicksAlongTheSplitAxisFromBothSidesEqualTheLocalOnes) {
    auto client = welcomed_client(server_->port());
    int version = 0;
    for (const json& eye : {json{-1, 0, 0}, json{1, 0.3, 0.2}, json{0.2, 1, 0}}) {
        const json scene_json = edited(test_scene(), {{"camera.eye_dir", eye}});
        client->send_scene(scene_json);
        ++version;
        const Scene scene = scene_from_json(scene_json);
        for (const double x : {16.5, 31.0, 33.7, 48.0})
            for (const bool displayed : {true, false})
                expect_pick_as_local(*client, scene, local_, {x, 30.5, displayed, 0.5, 0.02, 0.4}, version);
    }
}

TEST_F(ServerQuery, FocusMapsEqualTheLocalOnes) {
    auto client = welcomed_client(server_->port());
    // Seeds on and about the ranks' boundary (the spread's voxels come from both sides), inside,
    // outside the box and with a reach too small to hold a voxel centre.
    for (const server::FocusRequest& r :
         {server::FocusRequest{{30.5, 33.0, 28.0}, 8.0, 0}, server::FocusRequest{{10.0, 50.0, 40.0}, 0.0, 3},
          server::FocusRequest{{32.0, 32.0, 32.0}, 0.0, 1}, server::FocusRequest{{31.0, 20.0, 44.0}, 2.5, 2},
          server::FocusRequest{{90.0, -4.0, 32.0}, 5.0, 4}, server::FocusRequest{{31.5, 31.5, 31.5}, 0.2, 5}})
        expect_focus_as_local(*client, *local_, r, test_scene());
}

TEST_F(ServerQuery, TheFactsAreTheInformationPanesOwn) {
    auto client = welcomed_client(server_->port());
    EXPECT_EQ(local_->name(), "sphere");
    EXPECT_EQ(local_->dims(), glm::ivec3(64));
    expect_facts_as_local(*client, *local_);
    expect_facts_as_local(*client, *local_);  // the second from what the first reduced
}

// A non-cubic, anisotropic volume: its ranks split along its longest axis, where the slices,
// probes and picks below cross; every answer equals the local volume's.
TEST(ServerQueryShapes, ANonCubicVolumeAnswersAsTheLocalOne) {
    const json scene_json = edited(test_scene(), {{"volume.size", {52, 30, 37}},
                                                  {"volume.spacing", {0.9, 1.3, 1.1}},
                                                  {"image.width", 48},
                                                  {"image.height", 40},
                                                  {"camera.eye_dir", {1, 0.2, 0.1}}});
    ServerProcess server({write_scene_file(scene_json, "non_cubic.vseeds.json"), "--listen", "127.0.0.1:0"},
                         launcher_from_environment());
    ASSERT_TRUE(server.started()) << server.log();
    const Scene scene = scene_from_json(scene_json);
    const VolumePtr local = load_scene_volume(scene);
    auto client = welcomed_client(server.port());
    client->send_scene(scene_json);
    SlicePlane p = oblique_plane();
    p.centre = {23.4, 19.5, 20.0};
    EXPECT_GT(expect_slice_as_local(*client, *local, {p, 41, 29}), 0.0f);
    for (const double x : {0.0, 22.5, 23.4, 45.9}) {
        SlicePlane across = plane_across_x(x, 48.0);
        across.centre.y = 19.0;
        across.centre.z = 20.0;
        EXPECT_GT(expect_slice_as_local(*client, *local, {across, 33, 35}), 0.0f);
    }
    for (const glm::dvec3 w : {glm::dvec3(23.4, 19.5, 20.0), glm::dvec3(22.95, 10.0, 5.0), glm::dvec3(22.5, 10.0, 5.0),
                               glm::dvec3(22.0, 10.0, 5.0), glm::dvec3(45.9, 37.7, 39.6),
                               glm::dvec3(0.0, 0.0, 0.0), glm::dvec3(47.0, 10.0, 10.0)})
        expect_probe_as_local(*client, *local, w);
    for (const double x : {10.0, 24.0, 24.5, 37.0})
        for (const bool displayed : {true, false})
            expect_pick_as_local(*client, scene, local, {x, 20.5, displayed, 0.5, 0.02, 0.3}, 1);
    expect_focus_as_local(*client, *local, {{23.4, 19.5, 20.0}, 0.0, 0}, scene_json);
    expect_focus_as_local(*client, *local, {{22.9, 30.0, 21.0}, 3.0, 1}, scene_json);
    expect_facts_as_local(*client, *local);
}

// The rank count VSEEDS_MPI_NP asks the server to run at (0: one process).
int ranks_asked() {
    const std::vector<std::string> launcher = launcher_from_environment();
    return launcher.empty() ? 0 : std::stoi(launcher.back());
}

TEST_F(ServerQuery, TheServerRunsAtTheRanksAsked) {
    auto client = welcomed_client(server_->port());
    const server::RenderUpdate u = client->wait_for(client->send_scene(test_scene()));
    ASSERT_FALSE(u.done.is_null()) << u.error;
    if (ranks_asked() > 0) {
        EXPECT_EQ(u.done["stats"]["ranks"], ranks_asked());  // its answers above came from parts
    } else {
        EXPECT_FALSE(u.done["stats"].contains("ranks"));
    }
}

TEST_F(ServerQuery, AQuestionTheRanksRefuseIsAnErrorAndTheSessionGoesOn) {
    if (ranks_asked() == 0) GTEST_SKIP() << "one process holds the whole volume and refuses no step";
    auto client = welcomed_client(server_->port());
    // A step longer than the ranks' ghost layer: every rank refuses the render and the pick in
    // it alike; the server answers both with errors and goes on with the next question.
    const json long_step = edited(test_scene(), {{"sampling.step", 6.0}});
    const server::RenderUpdate refused = client->wait_for(client->send_scene(long_step));
    EXPECT_NE(refused.error.find("ghost"), std::string::npos) << refused.error;
    try {
        client->wait_for_answer(client->ask("pick", server::pick_request_json({32.0, 32.0, true, 0.5, 0.02, 0.5})));
        FAIL() << "a pick with a step longer than the ranks' ghost was answered";
    } catch (const server::ServerError& e) {
        EXPECT_NE(std::string(e.what()).find("ghost"), std::string::npos) << e.what();
    }
    expect_probe_as_local(*client, *local_, {31.5, 32.0, 32.0});
    const server::RenderUpdate fine = client->wait_for(client->send_scene(test_scene()));
    EXPECT_FALSE(fine.done.is_null()) << fine.error;
    expect_pick_as_local(*client, scene_from_json(test_scene()), local_, {32.0, 32.0, true, 0.5, 0.02, 0.5}, 2);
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
