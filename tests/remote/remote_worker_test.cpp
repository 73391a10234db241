// The remote worker's pictures against the local worker's on the same requests: a fresh render,
// a re-composite and an overlay painted from their dirty rectangles, newest wins, and the
// status it reports (round trip, the server's time).
#include <gtest/gtest.h>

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

constexpr float kOneStep = 1.0f / 255.0f;

class RemoteWorkerTest : public server_test::ServerTest {
protected:
    ui::RemoteTarget target() const { return {"127.0.0.1", server_->port(), ""}; }
    // The same scenes as requests for the remote (no volume) and the local worker.
    std::vector<ui::RenderRequest> requests(const std::vector<json>& scenes, bool local) const {
        std::vector<ui::RenderRequest> out;
        for (std::size_t i = 0; i < scenes.size(); ++i) out.push_back(request_from(scenes[i], i + 1, local ? local_ : nullptr));
        return out;
    }
};

std::vector<json> fresh_recomposite_overlay() {
    const json first = test_scene();
    const json opacity = edited(first, {{"opacity_map.points", {{0, 0}, {0.2, 0.1}, {1, 0.8}}}});
    const json moved = edited(opacity, {{"matte.seeds", {{{"position", {40, 30, 32}}, {"radius", 8}}}}});
    return {first, opacity, moved};
}

TEST_F(RemoteWorkerTest, PicturesPaintedFromRectanglesMatchTheLocalWorker) {
    ui::RemoteWorker remote(target());
    ui::RenderWorker local;
    const std::vector<json> scenes = fresh_recomposite_overlay();
    const WorkerRun r = run_requests(remote, requests(scenes, false));
    const WorkerRun l = run_requests(local, requests(scenes, true));
    ASSERT_EQ(r.finished.size(), 3u);
    ASSERT_EQ(l.finished.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_TRUE(r.finished[i].error.empty()) << r.finished[i].error;
        EXPECT_EQ(r.finished[i].stats.path, l.finished[i].stats.path) << "request " << i + 1;
        EXPECT_EQ(r.finished[i].version, i + 1);
    }
    EXPECT_EQ(r.finished[0].stats.path, RenderPath::fresh);
    EXPECT_EQ(r.finished[1].stats.path, RenderPath::recomposite);
    EXPECT_EQ(r.finished[2].stats.path, RenderPath::overlay);
    // The texture was painted only through each update's dirty rectangle.
    const ImageError e = compare_images(r.texture, l.texture);
    EXPECT_LE(e.max_abs, kOneStep + 1e-6f);
    // And it is the final image of the last request.
    EXPECT_LE(compare_images(*r.finished.back().image, l.texture).max_abs, kOneStep + 1e-6f);
}

TEST_F(RemoteWorkerTest, FloatPixelsAreExact) {
    ui::RemoteWorker remote(target(), server::PixelFormat::float_rgb);
    ui::RenderWorker local;
    const std::vector<json> scenes = fresh_recomposite_overlay();
    const WorkerRun r = run_requests(remote, requests(scenes, false));
    const WorkerRun l = run_requests(local, requests(scenes, true));
    EXPECT_EQ(compare_images(r.texture, l.texture).max_abs, 0.0);
}

TEST_F(RemoteWorkerTest, TheNewestOfAQuickBurstIsTheOneFinished) {
    ui::RemoteWorker remote(target());
    ASSERT_TRUE(wait_until([&] { return remote.link().connected; })) << remote.link().problem;
    std::vector<json> scenes;
    for (double azimuth : {0.0, 1.0, 2.0, 3.0}) {
        const double a = azimuth * 0.4;
        scenes.push_back(edited(test_scene(), {{"camera.eye_dir", {std::cos(a), -std::sin(a), 0.2}}}));
    }
    const std::vector<ui::RenderRequest> rs = requests(scenes, false);
    for (const ui::RenderRequest& r : rs) remote.submit(r);
    Image texture;
    std::vector<std::uint64_t> finished;
    ASSERT_TRUE(wait_until([&] {
        while (auto u = remote.take()) {
            vs::testing::apply(texture, *u);
            if (u->finished) finished.push_back(u->version);
        }
        return !finished.empty() && finished.back() == 4 && remote.idle();
    }));
    EXPECT_EQ(finished, std::vector<std::uint64_t>{4});
    ui::RenderWorker local;
    const WorkerRun l = run_requests(local, {request_from(scenes.back(), 1, local_)});
    EXPECT_LE(compare_images(texture, l.texture).max_abs, kOneStep + 1e-6f);
}

TEST_F(RemoteWorkerTest, ACameraDragsPolicySkipsTheServersCacheAsItSkipsTheLocalOne) {
    ui::RemoteWorker remote(target());
    ui::RenderWorker local;
    std::vector<ui::RenderRequest> r = requests({test_scene()}, false), l = requests({test_scene()}, true);
    r[0].policy.use_cache = l[0].policy.use_cache = false;
    const WorkerRun rr = run_requests(remote, r), lr = run_requests(local, l);
    ASSERT_EQ(rr.finished.size(), 1u);
    ASSERT_EQ(lr.finished.size(), 1u);
    EXPECT_EQ(lr.finished[0].stats.cache_stride, 0);
    EXPECT_EQ(rr.finished[0].stats.cache_stride, lr.finished[0].stats.cache_stride);
    EXPECT_EQ(rr.finished[0].stats.samples_cached, 0u);
    EXPECT_LE(compare_images(rr.texture, lr.texture).max_abs, kOneStep + 1e-6f);
}

TEST_F(RemoteWorkerTest, TheLinkReportsTheRoundTripAndTheServersTime) {
    ui::RemoteWorker remote(target());
    const WorkerRun r = run_requests(remote, requests({test_scene()}, false));
    ASSERT_EQ(r.finished.size(), 1u);
    const ui::WorkerLink link = remote.link();
    EXPECT_TRUE(link.remote);
    EXPECT_TRUE(link.connected);
    EXPECT_EQ(link.server, target().text());
    EXPECT_GT(link.server_ms, 0.0);
    EXPECT_EQ(link.server_ms, r.finished[0].stats.ms);
    EXPECT_GE(link.round_trip_ms, link.server_ms);  // the round trip holds the render
    // The stages: the server's from its done stats, this side's measured on the way.
    const ui::LinkStages& g = link.stages;
    EXPECT_GT(g.patches, 0);
    EXPECT_GT(g.payload_bytes, 0u);
    // One process unless the tests run against a data-parallel server (VSEEDS_MPI_NP).
    EXPECT_EQ(g.ranks, server_test::ranks_from_environment());
    if (g.ranks == 1) {
        EXPECT_EQ(g.compositing_ms, 0.0);
    }
    for (const double ms : {g.render_ms, g.encoding_ms, g.sending_ms, g.transfer_ms, g.decoding_ms, g.painting_ms})
        EXPECT_GE(ms, 0.0);
    EXPECT_GT(g.decoding_ms + g.painting_ms, 0.0);
    EXPECT_LE(g.render_ms + g.encoding_ms + g.sending_ms, g.server_ms);
    EXPECT_LE(g.server_ms, link.round_trip_ms);
    // The server's memory for the information pane: one peak per rank, each a process's.
    ASSERT_EQ(g.peak_rss_bytes.size(), std::size_t(g.ranks));
    for (const std::uint64_t bytes : g.peak_rss_bytes) EXPECT_GT(bytes, std::uint64_t(8) << 20);
    EXPECT_TRUE(remote.welcome()["volume"]["dims"] == json({64, 64, 64}));
}

}  // namespace
}  // namespace vs::remote_test
