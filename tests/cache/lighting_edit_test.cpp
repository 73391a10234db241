// Lighting edits re-composite from the cached normal codes and equal uncached renders of the new lighting.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "core/cache/sample_cache.h"
#include "test_support.h"

namespace vs {
namespace {

using Edit = std::pair<std::string, std::function<void(LightingSettings&)>>;

// One edit of each lighting setting, every one far enough to change the image visibly.
std::vector<Edit> lighting_edits() {
    return {
        {"ka", [](LightingSettings& l) { l.ka = 0.4; }},
        {"kd", [](LightingSettings& l) { l.kd = 0.2; }},
        {"ks", [](LightingSettings& l) { l.ks = 0.8; }},
        {"m", [](LightingSettings& l) { l.m = 3.0; }},
        {"light_dir", [](LightingSettings& l) { l.light_dir = {0.6, 0.3, 1.0}; }},
        {"two_sided", [](LightingSettings& l) { l.two_sided = !l.two_sided; }},
        {"depth_cue", [](LightingSettings& l) { l.depth_cue = !l.depth_cue; }},
        {"k", [](LightingSettings& l) { l.depth_cue = true, l.k = 0.3; }},
    };
}

// Renders `s`, applies each edit on the same caches in turn, and checks every edit's path and
// image: the same as a fill of the edited scene in new caches (the same values and normal
// codes, shaded through the same table), and within `bound` of an uncached render of it (the
// cache's value quantisation: 1/255 at 16 bits, the 8-bit bound of cache_test.cpp at 8).
void expect_lighting_edits_recomposite(Scene s, const VolumePtr& volume, const std::string& what,
                                       double bound = 1.0 / 255) {
    RenderCaches caches;
    CancelToken never;
    const RenderResult first = render(s, volume, caches, never);
    ASSERT_EQ(first.stats.path, RenderPath::fresh) << what;
    Image before = first.image;
    for (const auto& [name, edit] : lighting_edits()) {
        edit(s.lighting);
        const RenderResult r = render(s, volume, caches, never);
        EXPECT_EQ(r.stats.path, RenderPath::recomposite) << what << ": " << name;
        EXPECT_EQ(r.stats.samples, 0u) << what << ": " << name << " took no sample";
        RenderCaches fresh_caches;
        const RenderResult filled = render(s, volume, fresh_caches, never);
        EXPECT_LE(compare_images(r.image, filled.image).max_abs, 1e-6) << what << ": " << name << " against a fill";
        const Image uncached = testing::uncached_image(s, volume);
        EXPECT_LE(compare_images(r.image, uncached).max_abs, bound) << what << ": " << name;
        // The edit shows: a re-composite that kept the old shades would fail here.
        EXPECT_GT(compare_images(before, uncached).max_abs, 4.0 / 255) << what << ": " << name << " changed nothing";
        before = r.image;
    }
}

TEST(LightingEdit, EachSettingRecompositesAndMatchesAnUncachedRender) {
    expect_lighting_edits_recomposite(testing::small_head_scene(48), testing::small_head(), "orthographic");
}

TEST(LightingEdit, PerspectiveRaysKeepTheirOwnHighlight) {
    Scene s = testing::small_head_scene(48);
    s.camera.projection = Projection::perspective;
    s.camera.fov_y_deg = 40;
    expect_lighting_edits_recomposite(s, testing::small_head(), "perspective");
}

TEST(LightingEdit, EightBitValuesAndPreintegratedSegments) {
    Scene s = testing::small_head_scene(48);
    s.sampling.value_bits = 8;
    expect_lighting_edits_recomposite(s, testing::small_head(), "8-bit", 20.0 / 255);
    Scene p = testing::small_head_scene(48);
    p.sampling.preintegrated = true;
    expect_lighting_edits_recomposite(p, testing::small_head(), "pre-integrated");
}

// With the matte on, a lighting edit after an overlay re-composites everything (the chunk
// composites the overlay kept were shaded with the old lighting), and a seed move after it is
// an overlay again that equals the full re-composite.
TEST(LightingEdit, ForgetsChunkCompositesAndRayPrefixes) {
    Scene s = testing::small_head_scene(48);
    s.matte.enabled = true;
    s.matte.mx = 2.0;
    s.matte.seeds = {{{128, 128, 128}, 30}};
    RenderCaches caches;
    CancelToken never;
    render(s, testing::small_head(), caches, never);
    s.matte.seeds[0].position.x += 8;
    const std::size_t before_overlay = caches.sample_cache_bytes();
    ASSERT_EQ(render(s, testing::small_head(), caches, never).stats.path, RenderPath::overlay);
    ASSERT_GT(caches.sample_cache_bytes(), before_overlay) << "the overlay kept chunk composites";
    s.lighting.kd = 0.3;
    const RenderResult lit = render(s, testing::small_head(), caches, never);
    EXPECT_EQ(lit.stats.path, RenderPath::recomposite);
    EXPECT_LE(compare_images(lit.image, testing::uncached_image(s, testing::small_head())).max_abs, 1.0 / 255);
    s.matte.seeds[0].position.x -= 4;
    const RenderResult moved = render(s, testing::small_head(), caches, never);
    EXPECT_EQ(moved.stats.path, RenderPath::overlay);
    Scene whole = s;
    whole.render.overlay = false;
    RenderCaches other;
    const RenderResult full = render(whole, testing::small_head(), other, never);
    EXPECT_LE(compare_images(moved.image, full.image).max_abs, 1e-6);
}

// The cache's bytes per sample did not grow when the shade gave way to the normal code.
TEST(LightingEdit, BytesPerStoredSampleAreUnchanged) {
    EXPECT_EQ(sizeof(CachedSample16), 4u);
    EXPECT_EQ(sizeof(CachedSample8), 3u);
}

}  // namespace
}  // namespace vs
