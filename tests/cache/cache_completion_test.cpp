// Idle-time completion of the lazy cache: after it a reveal is a re-composite that samples nothing, and stays exact.
#include <gtest/gtest.h>

#include "core/parallel/volume_parts.h"
#include "core/render/cache_completion.h"
#include "core/volume/grid_split.h"
#include "test_support.h"

namespace vs {
namespace {

constexpr double kLevel = 1.0 / 255;

// Opaque skin: the fill stops at it (early termination) and never samples the bone behind.
Scene opaque_skin_head() {
    Scene s = testing::small_head_scene(40);
    s.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {900, 1}, {1100, 1}, {1300, 0}, {2000, 0}, {2400, 0.8}};
    return s;
}

// The same head with the skin nearly clear: bone shows through.
Scene revealed(Scene s) {
    s.opacity_map.explicit_points() = {{0, 0}, {700, 0}, {900, 0.02}, {1100, 0.02}, {1300, 0}, {2000, 0}, {2400, 0.8}};
    return s;
}

double error_against_uncached(const RenderResult& r, const Scene& s, const VolumePtr& volume) {
    return compare_images(r.image, testing::uncached_image(s, volume)).max_abs;
}

TEST(CacheCompletion, AfterItARevealSamplesNothingAndIsExact) {
    const VolumePtr head = testing::small_head();
    const Scene s = opaque_skin_head();
    RenderCaches caches;
    CancelToken never;
    const RenderResult fill = render(s, head, caches, never);
    const std::size_t lazy_bytes = caches.sample_cache_bytes();
    const CompletionStats done = complete_sample_cache(s, head, caches, never);
    EXPECT_TRUE(done.completed);
    EXPECT_GT(done.samples, fill.stats.samples) << "most of the volume lies behind the skin";
    EXPECT_GT(caches.sample_cache_bytes(), lazy_bytes);
    // Nothing is left: completing again takes no sample.
    EXPECT_EQ(complete_sample_cache(s, head, caches, never).samples, 0u);
    const Scene reveal = revealed(s);
    const RenderResult r = render(reveal, head, caches, never);
    EXPECT_EQ(r.stats.path, RenderPath::recomposite);
    EXPECT_EQ(r.stats.samples, 0u) << "a reveal after completion re-composites";
    EXPECT_LE(error_against_uncached(r, reveal, head), kLevel);
    // Air and every transparent range too: the whole volume shown samples nothing either.
    Scene all = reveal;
    all.opacity_map.explicit_points() = {{0, 0.01}, {3000, 0.01}};
    const RenderResult everything = render(all, head, caches, never);
    EXPECT_EQ(everything.stats.samples, 0u);
    EXPECT_LE(error_against_uncached(everything, all, head), kLevel);
}

TEST(CacheCompletion, ACancelledCompletionLeavesAValidCache) {
    const VolumePtr head = testing::small_head();
    const Scene s = opaque_skin_head();
    RenderCaches caches;
    CancelToken never, cancelled;
    render(s, head, caches, never);
    cancelled.cancel();
    EXPECT_FALSE(complete_sample_cache(s, head, caches, cancelled).completed);
    const Scene reveal = revealed(s);
    const RenderResult r = render(reveal, head, caches, never);
    EXPECT_EQ(r.stats.path, RenderPath::recomposite);
    EXPECT_LE(error_against_uncached(r, reveal, head), kLevel);
}

TEST(CacheCompletion, DoesNothingForAnotherViewOrWithoutACache) {
    const VolumePtr head = testing::small_head();
    Scene s = opaque_skin_head();
    RenderCaches caches;
    CancelToken never;
    EXPECT_EQ(complete_sample_cache(s, head, caches, never).samples, 0u) << "nothing rendered yet";
    render(s, head, caches, never);
    Scene moved = s;
    moved.camera.eye_dir = {1, 0, 0};
    EXPECT_EQ(complete_sample_cache(moved, head, caches, never).samples, 0u) << "the cache is of another view";
    s.render.cache = false;
    EXPECT_EQ(complete_sample_cache(s, head, caches, never).samples, 0u);
}

TEST(CacheCompletion, ANewViewGivesTheCompletedMemoryBack) {
    const VolumePtr head = testing::small_head();
    Scene s = opaque_skin_head();
    RenderCaches caches;
    CancelToken never;
    render(s, head, caches, never);
    complete_sample_cache(s, head, caches, never);
    const std::size_t completed = caches.sample_cache_bytes();
    s.camera.eye_dir = glm::normalize(glm::dvec3(1, 0.2, 0.1));
    render(s, head, caches, never);
    EXPECT_LT(caches.sample_cache_bytes(), completed * 3 / 4) << "the lazy fill of the new view keeps only what it needs";
}

TEST(CacheCompletion, APartCompletesItsOwnRuns) {
    const VolumePtr head = testing::small_head();
    const GridSplit split = split_grid(head->dims(), 2);
    const VolumePtr part = extract_part(*head, split, 1, 4);
    const Scene s = opaque_skin_head();
    RenderCaches caches;
    CancelToken never;
    render(s, part, caches, never);
    EXPECT_TRUE(complete_sample_cache(s, part, caches, never).completed);
    const RenderResult r = render(revealed(s), part, caches, never);
    EXPECT_EQ(r.stats.path, RenderPath::recomposite);
    EXPECT_EQ(r.stats.samples, 0u);
}

}  // namespace
}  // namespace vs
