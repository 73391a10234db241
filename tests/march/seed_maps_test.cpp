// The seeds' own classifications: the coverage table the transparency tests read, and their reuse
// between frames.
#include <gtest/gtest.h>

#include "core/march/seed_maps.h"

namespace vs {
namespace {

constexpr ValueRange kRange{0.0f, 3000.0f};

Scene scene_with_seeds() {
    Scene s;
    s.matte.enabled = true;
    s.opacity_map.explicit_points() = {{0, 0}, {500, 0}, {800, 0.1}, {1000, 0}, {3000, 0}};
    Seed own{{10, 0, 0}, 5.0};
    own.opacity_map = OpacityMapSettings{OpacityPoints{{1900, 0}, {2000, 0.5}, {2100, 0}}, OpacityInterpolation::linear};
    s.matte.seeds = {own, {{0, 0, 0}, 5.0}};
    return s;
}

SeedMaps build(const Scene& s, SeedMapsCache* cache, bool pre = false) {
    const ClassificationTable global(s.colour_map, s.opacity_map, kRange);
    return build_seed_maps(Matte::from_scene(s, 1.0), s, global, kRange, pre, 0.2f, 0.5f, false, cache);
}

TEST(SeedMaps, TheCoverageIsTransparentOnlyWhereTheGlobalAndEverySeedMapAre) {
    const SeedMaps maps = build(scene_with_seeds(), nullptr);
    ASSERT_TRUE(maps.coverage);
    ASSERT_TRUE(maps.of(0));
    EXPECT_FALSE(maps.of(1));  // on the global maps
    EXPECT_FALSE(maps.of(7));
    EXPECT_FALSE(maps.coverage->transparent_between(1950, 2050));  // the seed's band
    EXPECT_FALSE(maps.coverage->transparent_between(850, 900));    // the global band
    EXPECT_TRUE(maps.coverage->transparent_between(1200, 1700));
    // Without seed maps there is nothing to build or cover.
    Scene plain = scene_with_seeds();
    plain.matte.seeds[0].opacity_map.reset();
    EXPECT_FALSE(build(plain, nullptr).coverage);
}

TEST(SeedMaps, AFrameWhoseSeedsKeptTheirMapsReusesTheirClassifications) {
    SeedMapsCache cache;
    Scene s = scene_with_seeds();
    const auto first = build(s, &cache).of_seed[0];
    s.matte.seeds[0].position = {20, 5, 0};  // moved: the same maps
    s.matte.seeds[0].radius = 9.0;
    EXPECT_EQ(build(s, &cache).of_seed[0], first);
    s.matte.seeds.push_back(s.matte.seeds[0]);  // a second seed on the same maps shares it
    const SeedMaps two = build(s, &cache);
    EXPECT_EQ(two.of_seed[0], first);
    EXPECT_EQ(two.of_seed[2], first);
    s.matte.seeds[0].opacity_map->explicit_points()[1].alpha = 0.9;  // edited: built again
    const auto edited = build(s, &cache).of_seed[0];
    EXPECT_NE(edited, first);
    EXPECT_NEAR(edited->opacity(2000.0), 0.9, 1e-12);
    EXPECT_NE(build(s, &cache, true).of_seed[0], edited);  // pre-integrated: pairs too
}

}  // namespace
}  // namespace vs
