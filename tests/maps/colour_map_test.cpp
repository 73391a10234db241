// Colour maps: interpolation in RGB and Oklab at and between keys, presets placed on a range.
#include <gtest/gtest.h>

#include <random>

#include "core/maps/colour_presets.h"
#include "core/maps/map_resolve.h"
#include "core/maps/transfer_function.h"

namespace vs {
namespace {

void expect_rgb(glm::dvec3 got, glm::dvec3 want, double tol, const std::string& what) {
    EXPECT_NEAR(got.x, want.x, tol) << what;
    EXPECT_NEAR(got.y, want.y, tol) << what;
    EXPECT_NEAR(got.z, want.z, tol) << what;
}

ColourMapSettings three_keys(ColourSpace space) {
    return {ColourKeys{{0, {0, 0, 0}}, {10, {1, 0, 0}}, {20, {1, 1, 1}}}, space};
}

TEST(ColourMap, RgbIsExactAtKeysAndLinearBetween) {
    const ColourFunction f(three_keys(ColourSpace::rgb), {0, 20});
    expect_rgb(f(0), {0, 0, 0}, 1e-12, "key 0");
    expect_rgb(f(10), {1, 0, 0}, 1e-12, "key 10");
    expect_rgb(f(20), {1, 1, 1}, 1e-12, "key 20");
    expect_rgb(f(2.5), {0.25, 0, 0}, 1e-12, "between 0 and 10");
    expect_rgb(f(15), {1, 0.5, 0.5}, 1e-12, "between 10 and 20");
}

TEST(ColourMap, OklabIsExactAtKeysAndPerceptualBetween) {
    const ColourFunction f(three_keys(ColourSpace::oklab), {0, 20});
    expect_rgb(f(0), {0, 0, 0}, 1e-6, "key 0");
    expect_rgb(f(10), {1, 0, 0}, 1e-6, "key 10");
    expect_rgb(f(20), {1, 1, 1}, 1e-6, "key 20");
    // Halfway from black to white in Oklab is L = 0.5: linear luminance 0.125, which sRGB
    // encodes as 0.3895 (RGB interpolation would give 0.5).
    const ColourFunction grey({ColourKeys{{0, {0, 0, 0}}, {1, {1, 1, 1}}}, ColourSpace::oklab}, {0, 1});
    const double srgb_of_eighth = 1.055 * std::pow(0.125, 1 / 2.4) - 0.055;
    expect_rgb(grey(0.5), glm::dvec3(srgb_of_eighth), 1e-4, "Oklab midpoint grey");
    // Between two equal colours every space gives that colour.
    const ColourFunction flat({ColourKeys{{0, {0.2, 0.6, 0.4}}, {1, {0.2, 0.6, 0.4}}}, ColourSpace::oklab}, {0, 1});
    expect_rgb(flat(0.37), {0.2, 0.6, 0.4}, 1e-6, "constant segment");
}

TEST(ColourMap, OklabRoundTripsLinearSrgb) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 1000; ++i) {
        const glm::dvec3 c(u(rng), u(rng), u(rng));
        // The published 10-digit matrices invert each other to about 2e-7.
        expect_rgb(oklab_to_linear_srgb(linear_srgb_to_oklab(c)), c, 1e-6, "round trip");
    }
    // Reference values from Ottosson's definition: white is L = 1 with no chroma.
    expect_rgb(linear_srgb_to_oklab({1, 1, 1}), {1, 0, 0}, 1e-4, "white");
    expect_rgb(linear_srgb_to_oklab({1, 0, 0}), {0.62796, 0.22486, 0.12585}, 1e-4, "red");
}

TEST(ColourMap, NormalisedPresetIsStretchedOverTheRange) {
    ColourMapSettings map;
    map.source = ColourPresetSource{"grayscale"};
    const ColourFunction f(map, {100, 300});
    expect_rgb(f(100), {0, 0, 0}, 1e-12, "range min");
    expect_rgb(f(150), {0.25, 0.25, 0.25}, 1e-12, "quarter");
    expect_rgb(f(300), {1, 1, 1}, 1e-12, "range max");
}

TEST(ColourMap, DataUnitPresetIgnoresTheRange) {
    ColourMapSettings map;
    map.source = ColourPresetSource{"ct-bone"};
    const ColourPreset* p = find_colour_preset("ct-bone");
    ASSERT_NE(p, nullptr);
    ASSERT_FALSE(p->normalised);
    for (ValueRange r : {ValueRange{0, 3272}, ValueRange{0, 4095}}) {
        const std::vector<ColourKey> keys = resolved_keys(map, r);
        ASSERT_EQ(keys.size(), p->keys.size());
        for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(keys[i].value, p->keys[i].value);
    }
}

TEST(ColourMap, ExplicitKeysAreUntouchedWithoutAPreset) {
    const ColourMapSettings map = three_keys(ColourSpace::rgb);
    const std::vector<ColourKey> keys = resolved_keys(map, {-5, 5});
    ASSERT_EQ(keys.size(), 3u);
    EXPECT_EQ(keys[1].value, 10.0);
    EXPECT_EQ(keys[1].rgb, glm::dvec3(1, 0, 0));
}

TEST(ColourMap, EveryPresetIsValidAndEvaluates) {
    ASSERT_GE(colour_presets().size(), 8u);
    for (const ColourPreset& p : colour_presets()) {
        SCOPED_TRACE(p.name);
        EXPECT_EQ(find_colour_preset(p.name), &p);
        ASSERT_GE(p.keys.size(), 2u);
        for (std::size_t i = 0; i < p.keys.size(); ++i) {
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(p.keys[i].rgb, glm::dvec3(0))) &&
                        glm::all(glm::lessThanEqual(p.keys[i].rgb, glm::dvec3(1))));
            if (i > 0) { EXPECT_LT(p.keys[i - 1].value, p.keys[i].value); }
        }
        if (p.normalised) {
            EXPECT_EQ(p.keys.front().value, 0.0);
            EXPECT_EQ(p.keys.back().value, 1.0);
        }
        ColourMapSettings map;
        map.source = ColourPresetSource{p.name};
        map.space = p.space;
        const ColourFunction f(map, {0, 3272});
        expect_rgb(f(p.normalised ? 3272.0 : p.keys.back().value), p.keys.back().rgb, 1e-6, "last key");
    }
    for (const char* name : {"grayscale", "bone", "ct-skin-bone", "hot", "cool-warm", "viridis", "mri-warm"})
        EXPECT_NE(find_colour_preset(name), nullptr) << name;
    EXPECT_EQ(find_colour_preset("no-such-map"), nullptr);
}

}  // namespace
}  // namespace vs
