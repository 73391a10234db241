// Seeds with their own maps and cuts that remove give the same image in every render path: fresh,
// reference, the cache's fill, re-composites, overlays, progressive levels, pre-integrated, and
// the lazy cache's reveal of what only a seed's map shows (core/README.md, "Seeds with their own maps").
#include <gtest/gtest.h>

#include "core/seeds/focus_maps.h"
#include "test_support.h"

namespace vs {
namespace {

const glm::dvec3 kBrain(128, 128, 136);  // inside the head phantom's brain (value 1035)

// A seed in the brain on its focus maps, which show the brain the global maps hide.
Seed brain_seed(double radius = 40.0) {
    Seed s{kBrain, radius};
    const FocusMaps maps = seed_focus_maps(*testing::small_head(), kBrain, radius, 0);
    s.opacity_map = maps.opacity;
    s.colour_map = maps.colour;
    return s;
}

// Which of the new keys a scene uses.
enum class Variant {
    maps,
    removing_cut_facing_viewer,
    own_normals_and_floor,
    maps_preintegrated,
    cut_preintegrated,
    many_seeds_on_a_ray,  // more than MatteAlongRay::kInline, alternately with maps and without
};

// The small head, matte on, with three overlapping seeds: the brain seed on its focus maps, one
// on the global maps, and one whose own opacity shows only the bone.
Scene seeded_head(Variant v) {
    Scene s = testing::small_head_scene(64);
    s.matte.enabled = true;
    s.matte.mn = 0.3;
    s.matte.mx = 1.5;
    Seed plain{{100, 120, 150}, 30.0};
    Seed bone{{150, 100, 120}, 35.0};
    bone.opacity_map = OpacityMapSettings{OpacityPoints{{2000, 0}, {2400, 0.8}}, OpacityInterpolation::linear};
    s.matte.seeds = {brain_seed(), plain, bone};
    const bool pre = v == Variant::maps_preintegrated || v == Variant::cut_preintegrated;
    s.sampling.preintegrated = pre;
    if (v != Variant::maps && v != Variant::maps_preintegrated) {
        s.cut.enabled = true;
        s.cut.r_cut = 6.0;
        s.cut.floor = 0.0;
        s.cut.facing = CutFacing::viewer;
    }
    if (v == Variant::many_seeds_on_a_ray) {
        // Along the central ray, so that rays meet all of them.
        for (int k = 1; k <= 4; ++k) {
            Seed extra{kBrain + s.camera.eye_dir * (15.0 * k - 35.0), 22.0};
            if (k % 2) extra.opacity_map = s.matte.seeds[0].opacity_map;
            if (k == 3) extra.colour_map = ColourMapSettings{ColourKeys{{0, {0.2, 0.3, 1}}}, ColourSpace::rgb};
            s.matte.seeds.push_back(extra);
        }
    }
    if (v == Variant::own_normals_and_floor) {
        s.cut.facing = CutFacing::normal;
        s.cut.floor = 0.1;
        s.matte.seeds[0].cut_normal = glm::dvec3(0, 1, 0);
        s.matte.seeds[1].cut_normal = glm::dvec3(1, 0.5, 0);
    }
    return s;
}

Scene reference_of(Scene s) {
    s.render.reference = true;
    return s;
}

// The scene without the new keys: no seed maps, the paper's floor, the cut's own normal.
Scene without_new_keys(Scene s) {
    for (Seed& seed : s.matte.seeds) seed.opacity_map.reset(), seed.colour_map.reset(), seed.cut_normal.reset();
    s.cut.floor.reset();
    s.cut.facing = CutFacing::normal;
    return s;
}

// The keys must matter in the image for the paths' agreement to mean anything.
void expect_new_keys_matter(const Scene& s) {
    const Image with = testing::uncached_image(s, testing::small_head());
    const Image without = testing::uncached_image(without_new_keys(s), testing::small_head());
    EXPECT_GT(compare_images(with, without).max_abs, 0.05);
}

class SeedMapsPaths : public ::testing::TestWithParam<Variant> {};

// The fresh float path against the reference: the bound core/README.md states for the head
// scene (RMSE 1/255), here with the seeds' blend, floor and planes.
TEST_P(SeedMapsPaths, FreshIsWithinTheReferenceBound) {
    const Scene s = seeded_head(GetParam());
    expect_new_keys_matter(s);
    const Image fresh = testing::uncached_image(s, testing::small_head());
    const Image reference = render_once(reference_of(s), testing::small_head()).image;
    EXPECT_LT(compare_images(fresh, reference).rmse, 1.0 / 255);
}

// The cache's fill and a re-composite after an edit of the maps against uncached renders (the
// 16-bit cache's bound, 1/255 max abs).
TEST_P(SeedMapsPaths, FillAndRecompositeEqualFresh) {
    const Scene s = seeded_head(GetParam());
    expect_new_keys_matter(s);
    const RenderResult fill = render_once(s, testing::small_head());
    ASSERT_EQ(fill.stats.path, RenderPath::fresh);
    EXPECT_LT(compare_images(fill.image, testing::uncached_image(s, testing::small_head())).max_abs, 1.0 / 255);
    Scene floor_edit = s;
    floor_edit.cut.floor = 0.05;
    floor_edit.matte.mx = 2.0;
    const RenderResult re = testing::render_after(s, floor_edit, testing::small_head());
    ASSERT_EQ(re.stats.path, RenderPath::recomposite);
    EXPECT_LT(compare_images(re.image, testing::uncached_image(floor_edit, testing::small_head())).max_abs, 1.0 / 255);
}

// A seed's own map is a seed edit: an overlay of the seed's pixels, the full re-composite's bits,
// and within the cache's bound of a fresh render.
TEST_P(SeedMapsPaths, ASeedMapEditIsAnOverlayOfItsPixels) {
    const Scene s = seeded_head(GetParam());
    expect_new_keys_matter(s);
    Scene edited = s;
    auto& points = edited.matte.seeds[2].opacity_map->explicit_points();
    points = {{1500, 0}, {2400, 0.3}};
    edited.matte.seeds[0].colour_map = ColourMapSettings{ColourKeys{{0, {0, 1, 0}}, {3000, {0, 1, 1}}}, ColourSpace::rgb};
    testing::expect_overlay_equals_recomposite(s, edited, testing::small_head());
    const RenderResult overlay = testing::render_after(s, edited, testing::small_head());
    EXPECT_LT(overlay.stats.pixels_recomputed, std::uint64_t(64 * 64));
    EXPECT_LT(compare_images(overlay.image, testing::uncached_image(edited, testing::small_head())).max_abs,
              1.0 / 255);
}

// The last progressive level equals a non-progressive render exactly, cached and not.
TEST_P(SeedMapsPaths, TheLastProgressiveLevelIsTheRender) {
    expect_new_keys_matter(seeded_head(GetParam()));
    for (const bool cache : {false, true}) {
        Scene s = seeded_head(GetParam());
        s.render.cache = cache;
        Scene progressive = s;
        progressive.render.progressive = true;
        EXPECT_EQ(compare_images(render_once(progressive, testing::small_head()).image,
                                 render_once(s, testing::small_head()).image)
                      .max_abs,
                  0.0)
            << "cache " << cache;
    }
}

INSTANTIATE_TEST_SUITE_P(Variants, SeedMapsPaths,
                         ::testing::Values(Variant::maps, Variant::removing_cut_facing_viewer,
                                           Variant::own_normals_and_floor, Variant::maps_preintegrated,
                                           Variant::cut_preintegrated, Variant::many_seeds_on_a_ray));

// The brain is transparent on the global maps, so the fill leaves its chunks unsampled; giving
// the seed its focus maps must sample them (an overlay, not a new fill) and show the brain.
TEST(SeedMapsReveal, AFocusMapShowsWhatTheGlobalMapsHideAndTheLazyCacheSamplesIt) {
    for (const bool pre : {false, true}) {
        Scene hidden = testing::small_head_scene(64);
        hidden.sampling.preintegrated = pre;
        hidden.matte.enabled = true;
        hidden.matte.mn = 0.1;  // the skull in front fades, as the paper's matte makes it
        hidden.matte.mx = 1.5;
        hidden.matte.seeds = {{kBrain, 40.0}};
        Scene shown = hidden;
        shown.matte.seeds = {brain_seed()};
        CancelToken never;
        RenderCaches caches;
        const RenderResult before = render(hidden, testing::small_head(), caches, never);
        const RenderResult after = render(shown, testing::small_head(), caches, never);
        ASSERT_EQ(after.stats.path, RenderPath::overlay);
        // Plain, the fill left the brain's chunks unsampled (pre-integrated, their ranges widened
        // by a table node reach the skin's ramp, so the fill sampled them already).
        if (!pre) {
            EXPECT_GT(after.stats.samples, 0u) << "the revealed chunks were sampled";
        }
        const Image fresh = testing::uncached_image(shown, testing::small_head());
        EXPECT_LT(compare_images(after.image, fresh).max_abs, 1.0 / 255) << "pre " << pre;
        // At the seed the brain now shows, in the seed's colour (the palette's first, orange).
        const glm::vec3 was = before.image.at(32, 32), now = after.image.at(32, 32);
        EXPECT_GT(glm::length(now - was), 0.05) << "pre " << pre;
        EXPECT_GT(now.x - now.z, was.x - was.z + 0.04) << "pre " << pre << " was " << was.x << " " << was.y << " "
                                                       << was.z << " now " << now.x << " " << now.y << " " << now.z;
        ASSERT_GT(seed_palette_colour(0).x, seed_palette_colour(0).z + 0.5);
    }
}

// The new keys at their neutral values (the paper's floor stated, each seed's normal the cut's)
// take the unchanged path: the same bits as a scene without them, in every path.
TEST(SeedMapsNeutral, StatingThePapersFloorAndNormalChangesNoBit) {
    Scene s = testing::small_head_scene(64);
    s.matte.enabled = true;
    s.matte.mn = 0.3;
    s.matte.mx = 1.5;
    s.cut.enabled = true;
    s.cut.normal = {0.3, 1, 0};
    s.cut.r_cut = 6.0;
    s.matte.seeds = {{kBrain, 40.0}, {{100, 120, 150}, 30.0}};
    Scene stated = s;
    stated.cut.floor = s.matte.mn;
    for (Seed& seed : stated.matte.seeds) seed.cut_normal = s.cut.normal;
    for (const int path : {0, 1, 2}) {
        Scene a = s, b = stated;
        a.render.cache = b.render.cache = path == 1;
        a.render.reference = b.render.reference = path == 2;
        EXPECT_EQ(compare_images(render_once(a, testing::small_head()).image,
                                 render_once(b, testing::small_head()).image)
                      .max_abs,
                  0.0)
            << "path " << path;
    }
}

}  // namespace
}  // namespace vs
