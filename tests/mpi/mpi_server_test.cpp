// vseeds-server under mpirun at 1 to 4 ranks: each edit's picture equals a one-process render, the cached paths are taken, and faults (an unreadable file, a client gone mid-render, a refused scene, SIGTERM) leave no rank behind.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "mpi_server_helpers.h"
#include "server/server_test_helpers.h"
#include "server/timing_checks.h"

namespace vs::mpi_server_test {
namespace {

using nlohmann::json;
using server_test::edited;
using server_test::welcomed_client;

constexpr double kLevel = 1.0 / 255.0;

struct Step {
    const char* what;
    json set;
    const char* path;  // the path a one-process render takes, asserted there too; null: any
};

// An explorer session's kinds of edit, each after the one before.
std::vector<Step> session_steps() {
    return {
        {"opacity", {{"opacity_map.points", {{0, 0}, {0.2, 0.1}, {1, 0.9}}}}, "recomposite"},
        {"colour", {{"colour_map.keys", {{-1, 0.9, 0.2, 0.1}, {0.5, 0.3, 0.9, 0.3}, {1, 1, 1, 0.6}}}}, "recomposite"},
        {"lighting", {{"lighting.kd", 0.4}, {"lighting.ks", 0.6}, {"lighting.light_dir", {0.3, 0.6, 1}}}, "recomposite"},
        {"seed planted", {{"matte.seeds", {{{"position", {16, 24, 24}}, {"radius", 7}}, {{"position", {32, 30, 20}}, {"radius", 6}}}}}, "overlay"},
        {"seed moved", {{"matte.seeds", {{{"position", {16, 24, 24}}, {"radius", 7}}, {{"position", {30, 20, 26}}, {"radius", 6}}}}}, "overlay"},
        {"cut-away", {{"cut.enabled", true}, {"cut.normal", {0.3, 0.9, 0.2}}}, nullptr},
        {"camera", {{"camera.eye_dir", {0.8, -0.5, 0.3}}}, "fresh"},
    };
}

class MpiServer : public ::testing::TestWithParam<int> {};

TEST_P(MpiServer, EachEditEqualsAOneProcessRenderAndTakesTheCachedPath) {
    const int ranks = GetParam();
    const json scene = small_scene();
    auto server = start_server(ranks, scene, "equality_np" + std::to_string(ranks) + ".vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    // The summary the ranks reduced is the whole volume's.
    client->request_volume_info();
    const json info = client->receive().header["volume"];
    const VolumePtr whole = load_scene_volume(scene_from_json(scene));
    EXPECT_EQ(info["dims"], json({48, 48, 48}));
    EXPECT_EQ(info["range"], json({whole->range().min, whole->range().max}));
    EXPECT_EQ(info["histogram"], json(whole->histogram()));

    std::vector<json> scenes{scene};
    const server::RenderUpdate first = client->wait_for(client->send_scene(scene));
    ASSERT_FALSE(first.done.is_null()) << first.error;
    EXPECT_EQ(first.done["path"], "fresh");
    // Progressive levels: one composite per level, coarse to fine.
    std::vector<int> strides;
    for (const json& image : first.images()) strides.push_back(image["stride"]);
    EXPECT_EQ(strides, std::vector<int>({4, 2, 1}));
    EXPECT_EQ(first.done["stats"]["ranks"], ranks);
    ASSERT_EQ(first.done["stats"]["per_rank"].size(), std::size_t(ranks));
    for (const json& r : first.done["stats"]["per_rank"])
        for (const char* key : {"rank", "path", "samples", "bytes_sent", "samples_behind_opaque"})
            EXPECT_TRUE(r.contains(key)) << key << " in " << r.dump();
    EXPECT_LE(compare_images(client->image(), server_test::local_renders(scenes)).max_abs, kLevel);

    for (const Step& step : session_steps()) {
        scenes.push_back(edited(scenes.back(), step.set));
        const auto sent = std::chrono::steady_clock::now();
        const int version = client->send_edit(step.set);
        const server::RenderUpdate u = client->wait_for(version);
        const double round_trip_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count();
        ASSERT_FALSE(u.done.is_null()) << step.what << ": " << u.error;
        server_test::expect_consistent_timing(u, client->take_receive_timing(version), round_trip_ms, ranks, step.what);
        const std::vector<RenderResult> local = server_test::local_render_results(scenes);
        const std::string local_path = to_string(local.back().stats.path);
        EXPECT_EQ(u.done["path"], local_path) << step.what;
        if (step.path) {
            EXPECT_EQ(local_path, step.path) << step.what;
        }
        const ImageError e = compare_images(client->image(), local.back().image);
        EXPECT_LE(e.max_abs, kLevel) << step.what << ": RMSE " << e.rmse;
        EXPECT_EQ(u.done["stats"]["per_rank"].size(), std::size_t(ranks)) << step.what;
        if (std::string(local_path) == "overlay")
            for (const json& image : u.images()) {
                const json r = image["rect"];
                EXPECT_LT((r[2].get<int>() - r[0].get<int>()) * (r[3].get<int>() - r[1].get<int>()), 48 * 48)
                    << step.what << ": an overlay sends only what the seeds touch";
            }
    }
}

INSTANTIATE_TEST_SUITE_P(Ranks, MpiServer, ::testing::Values(1, 2, 3, 4),
                         ranks_name);

TEST(MpiServerFaults, AFileTheRanksCannotReadEndsTheServerNamingTheRank) {
    const std::string bad = ::testing::TempDir() + "/vseeds_mpi_server_half.nrrd";
    {
        std::ofstream out(bad, std::ios::binary);
        out << "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 40 40 40\nencoding: raw\nendian: little\n\n";
        out << std::string(40 * 40 * 20 * 2, '\0');  // half the data
    }
    server_test::ServerProcess server({bad, "--listen", "127.0.0.1:0"}, mpirun(3));
    EXPECT_FALSE(server.started());
    EXPECT_GT(server.exit_code(), 0) << server.log();
    EXPECT_NE(server.log().find("vseeds-server: rank "), std::string::npos) << server.log();
    EXPECT_NE(server.log().find("vseeds_mpi_server_half.nrrd"), std::string::npos) << server.log();
}

TEST(MpiServerFaults, ARefusedSceneIsRefusedByEveryRankAndTheServerGoesOn) {
    const json scene = small_scene();
    auto server = start_server(2, scene, "refused.vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    ASSERT_FALSE(client->wait_for(client->send_scene(scene)).done.is_null());
    // Valid as a scene, refused by the renderer of every rank: a step longer than their ghost.
    const server::RenderUpdate refused = client->wait_for(client->send_edit({{"sampling.step", 6}}));
    EXPECT_TRUE(refused.done.is_null());
    EXPECT_NE(refused.error.find("sampling.step"), std::string::npos) << refused.error;
    const server::RenderUpdate invalid = client->wait_for(client->send_edit({{"lighting.depth_cue.k", 0}}));
    EXPECT_NE(invalid.error.find("depth_cue.k"), std::string::npos) << invalid.error;
    // The ranks are still in step: the next edit renders, and equals a one-process render (the
    // session keeps a scene the renderer refused, as with one process: this edit mends it).
    const json good = {{"sampling.step", 0.5}, {"camera.eye_dir", {1, 0.2, 0}}};
    const server::RenderUpdate u = client->wait_for(client->send_edit(good));
    ASSERT_FALSE(u.done.is_null()) << u.error;
    EXPECT_LE(compare_images(client->image(), server_test::local_renders({edited(scene, good)})).max_abs, kLevel);
}

// A server at 2 ranks, and a client's render that takes seconds on both.
class MidRender : public ::testing::Test {
protected:
    void SetUp() override {
        server_ = start_server(2, scene_, "mid_render.vseeds.json");
        ASSERT_TRUE(server_->started()) << server_->log();
    }
    // The scene rendered, then the reference mode at 320^2 begun: returns its version.
    int start_slow_render(server::Client& client) {
        EXPECT_FALSE(client.wait_for(client.send_scene(scene_)).done.is_null());
        const int slow = client.send_edit({{"render.reference", true}, {"image.width", 320}, {"image.height", 320}});
        std::this_thread::sleep_for(std::chrono::milliseconds(300));  // every rank is rendering it
        return slow;
    }
    const json scene_ = small_scene();
    const json opacity_ = {{"opacity_map.points", {{0, 0}, {0.2, 0.1}, {1, 0.9}}}};
    std::unique_ptr<server_test::ServerProcess> server_;
};

TEST_F(MidRender, AClientLeavingCancelsEveryRankAndTheNextClientRecomposites) {
    start_slow_render(*welcomed_client(server_->port()));  // and the client leaves
    EXPECT_TRUE(server_->log_shows("cancelled", 10000)) << server_->log();
    auto second = welcomed_client(server_->port());
    const auto sent = std::chrono::steady_clock::now();
    const int version = second->send_scene(edited(scene_, opacity_));
    const server::RenderUpdate u = second->wait_for(version);
    const double round_trip_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count();
    ASSERT_FALSE(u.done.is_null()) << u.error;
    EXPECT_EQ(u.done["path"], "recomposite");
    // The cancelled render's composites are not counted as this one's.
    server_test::expect_consistent_timing(u, second->take_receive_timing(version), round_trip_ms, 2, "after a cancel");
    // Every rank kept its samples through the cancel.
    for (const json& r : u.done["stats"]["per_rank"]) EXPECT_EQ(r["path"], "recomposite") << r.dump();
    EXPECT_LE(compare_images(second->image(), server_test::local_renders({scene_, edited(scene_, opacity_)})).max_abs,
              kLevel);
}

TEST_F(MidRender, AnEditCancelsEveryRankAndTheNewestRecomposites) {
    auto client = welcomed_client(server_->port());
    const int slow = start_slow_render(*client);
    json set = {{"render.reference", false}, {"image.width", 48}, {"image.height", 48}};
    set.update(opacity_);
    const int fast = client->send_edit(set);
    const server_test::Overtaken o = server_test::wait_past(*client, slow, fast);
    ASSERT_TRUE(o.error.empty()) << o.error;
    EXPECT_EQ(o.fast_done["path"], "recomposite");  // the reference render left the samples cached
    EXPECT_TRUE(o.slow_cancelled);
    EXPECT_FALSE(o.slow_done);
    EXPECT_LE(compare_images(client->image(), server_test::local_renders({scene_, edited(scene_, set)})).max_abs,
              kLevel);
}

TEST(MpiServerFaults, SigtermToRankZeroEndsEveryRank) {
    auto server = start_server(3, small_scene(), "sigterm.vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    std::vector<int> pids;
    for (int r = 0; r < 3; ++r) pids.push_back(rank_pid(server->pid(), r));
    for (int pid : pids) ASSERT_GT(pid, 0);
    ::kill(pids[0], SIGTERM);
    EXPECT_EQ(server->exit_code(), 0) << server->log();  // waits up to 30 s
    for (int pid : pids) EXPECT_FALSE(alive(pid)) << "rank process " << pid << " outlived the server";
}

}  // namespace
}  // namespace vs::mpi_server_test
