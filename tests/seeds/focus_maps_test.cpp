// The focus maps a planted seed starts with: the band sits on the value under the seed, its width
// follows the spread there, and every input gives finite, deterministic maps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "core/maps/transfer_function.h"
#include "core/seeds/focus_maps.h"

namespace vs {
namespace {

// A 32^3 volume with value f(i, j, k), spacing 1, over a range fixed by two corner voxels.
template <class F>
Volume make_volume(F f, float lo = 0.0f, float hi = 1000.0f) {
    std::vector<float> v(32 * 32 * 32);
    for (int k = 0; k < 32; ++k)
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) v[std::size_t((k * 32 + j) * 32 + i)] = f(i, j, k);
    v.front() = lo;
    v.back() = hi;
    return Volume(32, 32, 32, glm::dvec3(1.0), std::move(v), ScalarType::f32, "test");
}

double band_opacity(const FocusMaps& m, const Volume& v, double value) {
    return OpacityFunction(m.opacity, v.range())(value);
}

TEST(FocusMaps, TheBandSitsOnTheTrilinearValueUnderTheSeed) {
    const Volume v = make_volume([](int i, int, int) { return float(10 * i + 100); });
    const FocusMaps m = seed_focus_maps(v, {12.5, 16, 16}, 10.0, 0);
    EXPECT_DOUBLE_EQ(m.centre, 225.0);
    EXPECT_DOUBLE_EQ(band_opacity(m, v, 225.0), kFocusOpacity);
    EXPECT_EQ(band_opacity(m, v, 225.0 + 2.5 * m.half_width), 0.0);
    EXPECT_EQ(band_opacity(m, v, 225.0 - 2.5 * m.half_width), 0.0);
}

TEST(FocusMaps, TheWidthIsTheInterquartileRangeNearTheSeed) {
    // Alternating 400 and 460 along x: the quartiles are the two values, so half-width 60.
    const Volume v = make_volume([](int i, int, int) { return i % 2 ? 460.0f : 400.0f; });
    const FocusMaps m = seed_focus_maps(v, {16, 16, 16}, 20.0, 0);
    EXPECT_DOUBLE_EQ(m.half_width, 60.0);
    EXPECT_DOUBLE_EQ(band_opacity(m, v, 400.0), kFocusOpacity);
    EXPECT_DOUBLE_EQ(band_opacity(m, v, 460.0), kFocusOpacity);
}

TEST(FocusMaps, TheWidthIsClampedToFractionsOfTheRange) {
    const Volume flat = make_volume([](int, int, int) { return 500.0f; });
    EXPECT_DOUBLE_EQ(seed_focus_maps(flat, {16, 16, 16}, 5.0, 0).half_width, kFocusMinHalfWidth * 1000.0);
    const Volume wild = make_volume([](int i, int j, int k) { return (i + j + k) % 2 ? 1000.0f : 0.0f; });
    EXPECT_DOUBLE_EQ(seed_focus_maps(wild, {16, 16, 16}, 5.0, 0).half_width, kFocusMaxHalfWidth * 1000.0);
}

TEST(FocusMaps, AConstantVolumeAndOddInputsGiveFiniteMaps) {
    const Volume constant = make_volume([](int, int, int) { return 7.0f; }, 7.0f, 7.0f);
    const double inf = std::numeric_limits<double>::infinity();
    for (const glm::dvec3 p : {glm::dvec3(16), glm::dvec3(-500, 1e9, 3), glm::dvec3(std::nan(""), 0, 0)})
        for (const double r : {0.0, 1.0, 1e6, inf}) {
            {
                const Volume* v = &constant;
                const FocusMaps m = seed_focus_maps(*v, p, r, 3);
                ASSERT_TRUE(std::isfinite(m.centre) && std::isfinite(m.half_width));
                EXPECT_GT(m.half_width, 0.0);
                const ClassificationTable table(m.colour, m.opacity, v->range());
                const glm::vec4 e = table.lookup(7.0f);
                EXPECT_TRUE(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z));
                EXPECT_FLOAT_EQ(e.w, float(kFocusOpacity));
            }
        }
}

TEST(FocusMaps, AreDeterministicForAnyRadius) {
    const Volume v = make_volume([](int i, int j, int k) { return float((i * 7 + j * 13 + k * 29) % 300); });
    const FocusMaps a = seed_focus_maps(v, {10, 11, 12}, 1e6, 2);
    const FocusMaps b = seed_focus_maps(v, {10, 11, 12}, 1e6, 2);
    EXPECT_EQ(a.opacity, b.opacity);
    EXPECT_EQ(a.colour, b.colour);
}

TEST(FocusMaps, EachSeedOfThePaletteHasItsOwnColour) {
    std::set<std::vector<double>> seen;
    for (int k = 0; k < kSeedPaletteSize; ++k) {
        const glm::dvec3 c = seed_palette_colour(k);
        seen.insert({c.x, c.y, c.z});
        EXPECT_EQ(seed_palette_colour(k + kSeedPaletteSize), c);
    }
    EXPECT_EQ(seen.size(), std::size_t(kSeedPaletteSize));
    const Volume v = make_volume([](int, int, int) { return 300.0f; });
    const ColourFunction c0(seed_focus_maps(v, {16, 16, 16}, 5, 0).colour, v.range());
    const ColourFunction c1(seed_focus_maps(v, {16, 16, 16}, 5, 1).colour, v.range());
    EXPECT_GT(glm::length(c0(300.0) - c1(300.0)), 0.2);
}

}  // namespace
}  // namespace vs
