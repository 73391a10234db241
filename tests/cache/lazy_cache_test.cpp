// The lazy sample cache: whatever was sampled when, every cached image equals an uncached fresh render.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/cache/sample_cache.h"
#include "core/march/chunk_range.h"
#include "core/march/ray_sampler.h"
#include "core/march/render_setup.h"
#include "core/view/camera.h"
#include "core/view/ray_geometry.h"
#include "random_edits.h"
#include "test_support.h"

namespace vs {
namespace {

constexpr double kLevel = 1.0 / 255;

double error_against_uncached(const RenderResult& r, const Scene& s,
                              const VolumePtr& volume = testing::small_head()) {
    return compare_images(r.image, testing::uncached_image(s, volume)).max_abs;
}

// The head phantom with opaque soft tissue: the skin stops every ray that meets it (with ERT),
// and the bone behind it is never sampled by the fill.
Scene opaque_skin_head() {
    Scene s = testing::small_head_scene(40);
    s.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {900, 1}, {1100, 1}, {1300, 0}, {2000, 0}, {2400, 0.8}};
    return s;
}

TEST(LazyCache, FillSamplesOnlyWhatTheSceneShows) {
    Scene s = opaque_skin_head();
    RenderCaches caches;
    CancelToken never;
    const RenderResult fill = render(s, testing::small_head(), caches, never);
    ASSERT_EQ(fill.stats.path, RenderPath::fresh);
    // Every sample of every ray: what a fill that sampled whole rays would take.
    const std::unique_ptr<RenderSetup> setup_ptr = make_render_setup(s, testing::small_head());
    const RenderSetup& setup = *setup_ptr;
    std::uint64_t every = 0;
    for (int y = 0; y < s.image.height; ++y)
        for (int x = 0; x < s.image.width; ++x) every += ray_geometry(setup.camera.pixel_ray(x, y), setup.box, setup.step).n;
    EXPECT_LT(fill.stats.samples, every / 2) << "early termination and skipping in the fill";
    EXPECT_LE(error_against_uncached(fill, s), kLevel);
}

// Skin made transparent after a fill that stopped at it: the re-composite samples the tails
// behind the skin itself and shows the bone exactly.
TEST(LazyCache, RevealAfterEarlyTermination) {
    Scene s = opaque_skin_head();
    RenderCaches caches;
    CancelToken never;
    render(s, testing::small_head(), caches, never);
    s.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {900, 0.02}, {1100, 0.02}, {1300, 0}, {2000, 0}, {2400, 0.8}};
    const RenderResult reveal = render(s, testing::small_head(), caches, never);
    ASSERT_EQ(reveal.stats.path, RenderPath::recomposite);
    EXPECT_GT(reveal.stats.samples, 0u) << "the tails behind the skin had to be sampled";
    EXPECT_LE(error_against_uncached(reveal, s), kLevel);
    // What it sampled is kept: the same maps again sample nothing new.
    s.colour_map.explicit_keys()[1].rgb = {0.5, 0.9, 0.5};
    const RenderResult again = render(s, testing::small_head(), caches, never);
    ASSERT_EQ(again.stats.path, RenderPath::recomposite);
    EXPECT_EQ(again.stats.samples, 0u);
    EXPECT_LE(error_against_uncached(again, s), kLevel);
}

// Bone and air transparent at the fill: chunks whose conservative range holds only such
// values are not sampled (on this small phantom every 8^3 block with bone also holds soft
// tissue, but air blocks are pure); making them visible samples them, exactly.
TEST(LazyCache, ChunkInTransparentRangeMadeVisible) {
    Scene s = testing::small_head_scene(40);
    s.opacity_map.explicit_points() = {{0, 0}, {800, 0}, {1000, 0.05}, {1100, 0}, {2400, 0}};
    RenderCaches caches;
    CancelToken never;
    const RenderResult fill = render(s, testing::small_head(), caches, never);
    EXPECT_LE(error_against_uncached(fill, s), kLevel);
    s.opacity_map.explicit_points() = {{0, 0}, {800, 0}, {1000, 0.05}, {1100, 0}, {2000, 0}, {2400, 0.6}};
    const RenderResult shown = render(s, testing::small_head(), caches, never);
    ASSERT_EQ(shown.stats.path, RenderPath::recomposite);
    EXPECT_LE(error_against_uncached(shown, s), kLevel);
    // Air made visible: every chunk that was skipped as empty is sampled now.
    s.opacity_map.explicit_points() = {{0, 0.01}, {100, 0.01}, {200, 0}, {2400, 0}};
    const RenderResult air = render(s, testing::small_head(), caches, never);
    ASSERT_EQ(air.stats.path, RenderPath::recomposite);
    EXPECT_GT(air.stats.samples, 0u);
    EXPECT_LE(error_against_uncached(air, s), kLevel);
}

// A narrow band: the skip grid's conservative ranges (8^3 blocks with their apron) let the
// fill sample many chunks whose samples all lie outside it. Plain, those keep only their exact
// range, so the cache stores fewer samples than the fill took; pre-integrated, they are kept
// (the next chunk starts at their last sample). Widening the band samples them again, exactly.
TEST(LazyCache, ChunkWhoseSamplesAreAllTransparentKeepsOnlyItsRange) {
    for (const bool preintegrated : {false, true}) {
        SCOPED_TRACE(preintegrated ? "pre-integrated" : "plain");
        Scene s = testing::small_head_scene(40);
        s.sampling.preintegrated = preintegrated;
        s.opacity_map.explicit_points() = {{0, 0}, {950, 0}, {1000, 0.1}, {1050, 0}, {2400, 0}};
        RenderCaches caches;
        CancelToken never;
        const RenderResult fill = render(s, testing::small_head(), caches, never);
        ASSERT_EQ(fill.stats.path, RenderPath::fresh);
        EXPECT_LE(error_against_uncached(fill, s), kLevel);
        if (preintegrated) EXPECT_GE(fill.stats.samples_cached, fill.stats.samples);
        else EXPECT_LT(fill.stats.samples_cached, fill.stats.samples * 3 / 4);
        s.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {1000, 0.1}, {1300, 0}, {2400, 0}};
        const RenderResult wider = render(s, testing::small_head(), caches, never);
        ASSERT_EQ(wider.stats.path, RenderPath::recomposite);
        EXPECT_GT(wider.stats.samples, 0u);
        EXPECT_LE(error_against_uncached(wider, s), kLevel);
    }
}

// After a fill every chunk entry says what its walk found, however the walk decided to sample
// it: a sampled chunk holds its samples' exact range; one not sampled, its conservative range
// (the blocks its samples fall in) or, sampled and found all transparent, its samples' exact
// range, which lies inside that. A fill samples a chunk the skip grid shows by its ends
// without finding its range first: its entry must not keep the widest range it starts with.
TEST(LazyCache, AFillLeavesEveryChunkWithItsOwnRange) {
    Scene s = testing::small_head_scene(40);
    s.opacity_map.explicit_points() = {{0, 0}, {950, 0}, {1000, 0.1}, {1050, 0}, {1800, 0}, {2000, 0.3}, {2400, 0}};
    RenderCaches caches;
    CancelToken never;
    const VolumePtr& head = testing::small_head();
    ASSERT_EQ(render(s, head, caches, never).stats.path, RenderPath::fresh);
    const SampleCache& cache = caches.sample_cache();
    const std::unique_ptr<RenderSetup> setup = make_render_setup(s, head);
    const GradientVolume grad(*head, s.sampling.gradient, GradientStorage::cells);  // for the sampler; not sampled
    const BlockRanges ranges(*head);
    const float step = cache.decode_step();
    int sampled = 0, ranges_only = 0;
    for (int y = 0; y < s.image.height; ++y)
        for (int x = 0; x < s.image.width; ++x) {
            const std::size_t r = cache.ray_index(x, y);
            const Ray ray = setup->camera.pixel_ray(x, y);
            const RayState<float> st = begin_ray<float>(*setup, ray, cache.geometry(r));
            const RaySampler sampler(*setup, grad, ray, st);
            for (std::uint32_t c = 0; c < cache.known(r); ++c) {
                const ChunkEntry& e = cache.entry(r, c);
                const int k0 = int(c * SampleCache::kChunk);
                const int n = int(std::min<std::uint64_t>(SampleCache::kChunk, cache.geometry(r).n - std::uint64_t(k0)));
                if (e.sampled()) {
                    const CachedSample16* samples = cache.chunk_samples<CachedSample16>(e);
                    std::uint16_t lo = 0xFFFF, hi = 0;
                    for (int j = 0; j < n; ++j) lo = std::min(lo, samples[j].value), hi = std::max(hi, samples[j].value);
                    ASSERT_EQ(e.min, lo) << "ray " << r << " chunk " << c;
                    ASSERT_EQ(e.max, hi) << "ray " << r << " chunk " << c;
                    ++sampled;
                    continue;
                }
                alignas(64) float qx[RaySampler::kLanes], qy[RaySampler::kLanes], qz[RaySampler::kLanes],
                    d[RaySampler::kLanes];
                sampler.positions(k0, n, qx, qy, qz, d);
                float lo = 0.0f, hi = 0.0f;
                chunk_value_range(ranges, qx, qy, qz, n, lo, hi);
                ASSERT_GE(cache.decode(e.min), lo - step) << "ray " << r << " chunk " << c;
                ASSERT_LE(cache.decode(e.max), hi + step) << "ray " << r << " chunk " << c;
                ++ranges_only;
            }
        }
    EXPECT_GT(sampled, 100);
    EXPECT_GT(ranges_only, 100);
}

// A re-composite cancelled after its first progressive level (which sampled some tails), then
// the same edit again: the cache was left consistent, and the result is exact.
TEST(LazyCache, CancelInTheMiddleOfLazySamplingThenSameEditIsExact) {
    Scene s = opaque_skin_head();
    s.render.progressive = true;
    RenderCaches caches;
    CancelToken never;
    render(s, testing::small_head(), caches, never);
    s.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {900, 0.03}, {1100, 0.03}, {1300, 0}, {2000, 0}, {2400, 0.7}};
    CancelToken cancel;
    int levels = 0;
    const LevelCallback cancel_after_first = [&](const Image&, const LevelReport&) {
        ++levels;
        cancel.cancel();
    };
    EXPECT_THROW(render(s, testing::small_head(), caches, cancel, cancel_after_first), RenderCancelled);
    EXPECT_EQ(levels, 1);
    const RenderResult after = render(s, testing::small_head(), caches, never);
    EXPECT_EQ(after.stats.path, RenderPath::recomposite);
    EXPECT_LE(error_against_uncached(after, s), kLevel);
    // The cancelled render's samples were kept: finishing took fewer than the whole reveal.
    RenderCaches other;
    Scene before = opaque_skin_head();
    before.render.progressive = true;
    render(before, testing::small_head(), other, never);
    const RenderResult whole = render(s, testing::small_head(), other, never);
    EXPECT_LT(after.stats.samples, whole.stats.samples);
    EXPECT_LE(compare_images(after.image, whole.image).max_abs, 1e-6);
}

// Sequence k's volume: the head for even k, Marschner-Lobb for odd.
const VolumePtr& sequence_volume(int k) {
    static const VolumePtr ml = make_marschner_lobb_phantom({33, 33, 33});
    return k % 2 == 0 ? testing::small_head() : ml;
}

Scene sequence_start(int k) {
    Scene s;
    if (k % 2 == 0) {
        s = testing::small_head_scene(32);
    } else {
        s.image.width = s.image.height = 32;
        s.camera.eye_dir = glm::normalize(glm::dvec3(-0.3, -1, 0.5));
        s.colour_map.explicit_keys() = {{0, {0.1, 0.2, 0.8}}, {0.5, {0.9, 0.5, 0.2}}, {1, {1, 1, 1}}};
        s.opacity_map.explicit_points() = {{0, 0}, {0.35, 0}, {0.5, 0.6}, {0.65, 0}, {1, 0}};
        s.matte.enabled = false;
    }
    s.render.progressive = k % 3 == 0;
    // A threshold as large as 1/255 would let two exact renders differ by about that much
    // (they may stop a chunk apart): the bound holds for thresholds well below it.
    s.render.ert = 1.0 / 1024;
    return s;
}

// 200 seeded sequences of edits; after each step the cached image (whatever path the renderer
// took: fill, re-composite with lazy sampling or after a lighting edit, overlay) equals an
// uncached fresh render.
TEST(LazyCache, RandomEditSequencesMatchUncachedRenders) {
    constexpr int kSequences = 200, kSteps = 6;
    int lazy_recomposites = 0, overlays = 0, lighting_recomposites = 0;
    for (int k = 0; k < kSequences; ++k) {
        testing::RandomEdits edits(std::uint32_t(1000 + k));
        Scene s = sequence_start(k);
        const VolumePtr& volume = sequence_volume(k);
        RenderCaches caches;
        CancelToken never;
        for (int step = 0; step < kSteps; ++step) {
            const LightingSettings lighting_before = s.lighting;
            if (step > 0) edits.apply(s, *volume);
            const RenderResult r = render(s, volume, caches, never);
            if (!(s.lighting == lighting_before) && r.stats.path == RenderPath::recomposite) ++lighting_recomposites;
            if (r.stats.path != RenderPath::fresh && r.stats.samples > 0) ++lazy_recomposites;
            if (r.stats.path == RenderPath::overlay) ++overlays;
            const double e = error_against_uncached(r, s, volume);
            ASSERT_LE(e, kLevel) << "sequence " << k << " step " << step << " path " << to_string(r.stats.path);
        }
    }
    // The sequences exercise what they are meant to.
    EXPECT_GT(lazy_recomposites, 20);
    EXPECT_GT(overlays, 10);
    EXPECT_GT(lighting_recomposites, 20);
}

}  // namespace
}  // namespace vs
