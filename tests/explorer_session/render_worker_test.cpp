// The render worker's hand-off between its thread and the UI's: the newest request wins, a stale
// render is cancelled and never reported finished, untaken levels merge, the last level always
// arrives, requests carry their policy, and shutdown stops a render in flight.
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/render/renderer.h"
#include "worker_test_helpers.h"

namespace vs::testing {
namespace {

using ui::RenderRequest;
using ui::RenderUpdate;
using ui::RenderWorker;

int variant_of(const Scene& s) { return int(s.image.background.x * 100.0 + 0.5); }

// What a synchronous render() of the same request gives.
Image render_now(const RenderRequest& request) {
    RenderCaches caches;
    const CancelToken never;
    return render(*request.scene, request.volume, caches, never, {}, request.policy).image;
}

std::vector<std::uint64_t> finished_versions(const std::vector<RenderUpdate>& updates) {
    std::vector<std::uint64_t> v;
    for (const RenderUpdate& u : updates)
        if (u.finished) v.push_back(u.version);
    return v;
}

TEST(RenderWorker, TheNewestOfSeveralQuickRequestsIsTheOnlyOneFinished) {
    Gate first_started, release;
    std::mutex mutex;
    std::vector<int> rendered;  // the variant of every scene the worker began
    RenderWorker worker([&](const Scene& s, const VolumePtr& v, RenderCaches& c, const CancelToken& t,
                            const LevelCallback& l, const RenderPolicy& p) {
        bool first;
        {
            std::lock_guard lock(mutex);
            first = rendered.empty();
            rendered.push_back(variant_of(s));
        }
        if (first) {
            first_started.open();
            release.wait();
        }
        return render(s, v, c, t, l, p);
    });
    worker.submit(request_for(tiny_scene(1), 1));
    ASSERT_TRUE(first_started.wait());
    for (int v = 2; v <= 5; ++v) worker.submit(request_for(tiny_scene(v), std::uint64_t(v)));
    release.open();
    const std::vector<RenderUpdate> updates = drain(worker);
    EXPECT_EQ(rendered, (std::vector<int>{1, 5})) << "queued requests replace each other";
    EXPECT_EQ(finished_versions(updates), std::vector<std::uint64_t>{5});
    for (const RenderUpdate& u : updates) EXPECT_EQ(u.version, 5u) << "the cancelled render posted a level";
}

// The stale render reaches its first level, a newer request arrives while that level is being
// handed over, and the render stops before its next level: no more of it is posted.
TEST(RenderWorker, AStaleRenderIsCancelledAtItsNextLevelAndNeverFinished) {
    Gate at_first_level, resume;
    std::atomic<bool> stale_cancelled{false};
    std::atomic<int> calls{0};
    RenderWorker worker([&](const Scene& s, const VolumePtr& v, RenderCaches& c, const CancelToken& t,
                            const LevelCallback& l, const RenderPolicy& p) {
        if (calls++ > 0) return render(s, v, c, t, l, p);
        int levels = 0;
        try {
            return render(s, v, c, t, [&](const Image& im, const LevelReport& r) {
                if (levels++ == 0) {
                    at_first_level.open();
                    resume.wait();
                }
                l(im, r);
            }, p);
        } catch (const RenderCancelled&) {
            stale_cancelled = levels == 1;
            throw;
        }
    });
    worker.submit(request_for(tiny_scene(1), 1));
    ASSERT_TRUE(at_first_level.wait());
    const auto newest = tiny_scene(2);
    worker.submit(request_for(newest, 2));
    resume.open();
    const std::vector<RenderUpdate> updates = drain(worker);
    EXPECT_TRUE(stale_cancelled) << "the stale render went on past its first level";
    EXPECT_EQ(finished_versions(updates), std::vector<std::uint64_t>{2});
    for (const RenderUpdate& u : updates) EXPECT_EQ(u.version, 2u) << "a stale level was posted after the newer request";
    ASSERT_FALSE(updates.empty());
    EXPECT_EQ(updates.back().image->pixels, render_now(request_for(newest, 2)).pixels);
}

TEST(RenderWorker, LevelsPostedBeforeTheUiTakesThemMergeIntoOneRectangle) {
    Gate posted, release;
    RenderWorker worker([&](const Scene&, const VolumePtr&, RenderCaches&, const CancelToken&,
                            const LevelCallback& l, const RenderPolicy&) {
        Image im(32, 32);
        l(im, LevelReport{4, 0.0, Rect{0, 0, 8, 8}});
        l(im, LevelReport{2, 0.0, Rect{16, 20, 32, 24}});
        posted.open();
        release.wait();
        RenderResult r{im, {}};
        r.stats.levels.push_back(LevelReport{1, 0.0, Rect{4, 4, 6, 6}});
        return r;
    });
    worker.submit(request_for(tiny_scene(1), 1));
    ASSERT_TRUE(posted.wait());
    const std::optional<RenderUpdate> u = worker.take();
    ASSERT_TRUE(u);
    EXPECT_FALSE(u->finished);
    EXPECT_EQ(u->version, 1u);
    EXPECT_EQ(u->stride, 2);
    const Rect d = u->dirty;
    EXPECT_EQ((std::vector<int>{d.x0, d.y0, d.x1, d.y1}), (std::vector<int>{0, 0, 32, 24}));
    EXPECT_FALSE(worker.take()) << "a taken update is gone from the mailbox";
    release.open();
    const std::vector<RenderUpdate> rest = drain(worker);
    ASSERT_EQ(rest.size(), 1u);
    EXPECT_TRUE(rest[0].finished);
    EXPECT_EQ(rest[0].dirty.x0, 4);
    EXPECT_EQ(rest[0].dirty.x1, 6);
}

// Seed moves arrive in bursts while the "UI" takes updates whenever it likes and copies their
// dirty rectangles into its texture: after the last burst the texture is the newest scene, so
// no level's rectangle was lost on the way. The last burst ends with the UI stalled through
// three renders: the last two put the seed on one side of the view, the one before them the
// other, whose pixels only the merged rectangle brings back.
TEST(RenderWorker, TheFinalLevelOfTheNewestRequestAlwaysArrives) {
    RenderWorker worker;
    Image texture;
    RenderUpdate last;  // the last update the "UI" took
    auto show = [&](const RenderUpdate& u) {
        apply(texture, u);
        last = u;
    };
    std::uint64_t version = 0;
    RenderRequest newest;
    for (int burst = 0; burst < 9; ++burst) {
        for (int i = 0; i < 1 + burst % 3; ++i) {
            newest = request_for(tiny_seed_scene(int(version + 2)), version + 1);
            worker.submit(newest);
            ++version;
            if (burst % 3 == 2) {
                // The UI stalls: renders finish one after another with nobody taking them.
                while (worker.busy()) std::this_thread::sleep_for(std::chrono::microseconds(200));
            } else if (auto u = worker.take()) {
                show(*u);
            }
        }
        if (burst % 2 == 1)
            for (const RenderUpdate& u : drain(worker)) show(u);
    }
    for (const RenderUpdate& u : drain(worker)) show(u);
    EXPECT_TRUE(last.finished);
    EXPECT_EQ(last.version, version);
    EXPECT_EQ(texture.pixels, render_now(newest).pixels);
    EXPECT_EQ(last.stats.path, RenderPath::overlay) << "the test meant to hand over partial rectangles";
}

TEST(RenderWorker, TheRequestsPolicyReachesTheRendererAndTheSceneStaysAsPublished) {
    RenderWorker worker;
    const auto scene = tiny_scene(1);
    ASSERT_TRUE(scene.scene->render.cache);
    worker.submit(request_for(scene, 1, false));
    std::vector<RenderUpdate> u = drain(worker);
    ASSERT_FALSE(u.empty());
    EXPECT_EQ(u.back().stats.cache_stride, 0) << "use_cache off renders without the sample cache";
    EXPECT_EQ(u.back().stats.cache_bytes, 0u);
    worker.submit(request_for(scene, 2, true));
    u = drain(worker);
    ASSERT_FALSE(u.empty());
    EXPECT_GT(u.back().stats.cache_stride, 0) << "the scene's own cache setting applies again";
}

TEST(RenderWorker, ShutdownCancelsARenderInFlight) {
    Gate started;
    std::atomic<bool> saw_cancel{false};
    const auto t0 = std::chrono::steady_clock::now();
    {
        RenderWorker worker([&](const Scene& s, const VolumePtr& v, RenderCaches& c, const CancelToken& t,
                                const LevelCallback& l, const RenderPolicy& p) {
            started.open();
            // A long render, as far as the worker knows: it ends when cancelled (or gives up).
            while (!t.cancelled() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            saw_cancel = t.cancelled();
            return render(s, v, c, t, l, p);
        });
        worker.submit(request_for(tiny_scene(1), 1));
        ASSERT_TRUE(started.wait());
    }
    EXPECT_TRUE(saw_cancel);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
}

TEST(RenderWorker, ShutdownRightAfterARealRequestReturns) {
    for (int i = 0; i < 5; ++i) {
        RenderWorker worker;
        worker.submit(request_for(tiny_scene(i), 1));
        if (i % 2) worker.submit(request_for(tiny_scene(i + 1), 2));
    }
    SUCCEED();
}

// The scene of tiny_scene(0) with opaque skin, completing its cache while idle, and the same
// scene with the skin made clear (a reveal).
std::pair<Published, Published> completing_and_revealed() {
    Published p = tiny_scene(0);
    Scene s = *p.scene;
    s.sampling.complete_when_idle = true;
    s.render.progressive = false;
    s.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {900, 1}, {1100, 1}, {1300, 0}, {2000, 0}, {2400, 0.8}};
    Scene clear = s;
    clear.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {900, 0.02}, {1100, 0.02}, {1300, 0}, {2000, 0}, {2400, 0.8}};
    return {{std::make_shared<const Scene>(s), p.volume}, {std::make_shared<const Scene>(clear), p.volume}};
}

bool wait_for_completions(const RenderWorker& worker, std::uint64_t n) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (worker.completions() < n)
        if (std::chrono::steady_clock::now() > deadline) return false;
        else std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return true;
}

TEST(RenderWorker, IdleAfterAFinalImageItCompletesTheCacheAndARevealThenSamplesNothing) {
    const auto [opaque, clear] = completing_and_revealed();
    RenderWorker worker;
    worker.submit(request_for(opaque, 1));
    const std::vector<RenderUpdate> first = drain(worker);
    ASSERT_FALSE(first.empty());
    EXPECT_GT(first.back().stats.samples, 0u);
    ASSERT_TRUE(wait_for_completions(worker, 1)) << "no completion within 20 s of the final image";
    worker.submit(request_for(clear, 2));
    const std::vector<RenderUpdate> reveal = drain(worker);
    ASSERT_FALSE(reveal.empty());
    ASSERT_TRUE(reveal.back().finished);
    EXPECT_EQ(reveal.back().stats.path, RenderPath::recomposite);
    EXPECT_EQ(reveal.back().stats.samples, 0u);
}

TEST(RenderWorker, ARequestDuringTheIdleDelayIsServedAtOnceWithoutACompletion) {
    const auto [opaque, clear] = completing_and_revealed();
    RenderWorker worker(&vs::render, std::chrono::seconds(60));
    worker.submit(request_for(opaque, 1));
    drain(worker);
    // Within the idle delay: no completion starts, the reveal samples what it needs itself.
    worker.submit(request_for(clear, 2));
    const std::vector<RenderUpdate> reveal = drain(worker);
    ASSERT_FALSE(reveal.empty());
    EXPECT_EQ(reveal.back().stats.path, RenderPath::recomposite);
    EXPECT_GT(reveal.back().stats.samples, 0u);
    EXPECT_EQ(worker.completions(), 0u);
}

TEST(RenderWorker, WithoutTheSceneKeyTheCacheStaysLazy) {
    auto [opaque, clear] = completing_and_revealed();
    Scene s = *opaque.scene;
    s.sampling.complete_when_idle = false;
    opaque.scene = std::make_shared<const Scene>(s);
    RenderWorker worker;
    worker.submit(request_for(opaque, 1));
    drain(worker);
    std::this_thread::sleep_for(RenderWorker::kIdleDelay * 3);
    EXPECT_EQ(worker.completions(), 0u);
}

}  // namespace
}  // namespace vs::testing
