// Colour keys and opacity points: interpolation, Oklab, and monotone cubic staying in range.
#include <gtest/gtest.h>

#include <random>

#include "core/maps/transfer_function.h"

namespace vs {
namespace {

TEST(ColourFunction, InterpolatesLinearlyInRgbAndClampsAtTheEnds) {
    ColourMapSettings c{ColourKeys{{0, {0, 0, 0}}, {10, {1, 0.5, 0}}}, ColourSpace::rgb};
    const ColourFunction f(c, {0, 10});
    EXPECT_NEAR(f(5).x, 0.5, 1e-12);
    EXPECT_NEAR(f(5).y, 0.25, 1e-12);
    EXPECT_NEAR(f(-3).x, 0.0, 1e-12);
    EXPECT_NEAR(f(30).x, 1.0, 1e-12);
    EXPECT_NEAR(f(10).y, 0.5, 1e-12);
}

TEST(ColourFunction, OklabRoundTripAndEndpoints) {
    for (glm::dvec3 c : {glm::dvec3(0.2, 0.5, 0.9), glm::dvec3(1, 0, 0), glm::dvec3(0.01, 0.99, 0.3)}) {
        const glm::dvec3 back = oklab_to_linear_srgb(linear_srgb_to_oklab(c));
        EXPECT_NEAR(back.x, c.x, 1e-6);
        EXPECT_NEAR(back.y, c.y, 1e-6);
        EXPECT_NEAR(back.z, c.z, 1e-6);
    }
    ColourMapSettings c{ColourKeys{{0, {1, 0, 0}}, {1, {0, 0, 1}}}, ColourSpace::oklab};
    const ColourFunction f(c, {0, 1});
    EXPECT_NEAR(f(0).x, 1.0, 1e-6);
    EXPECT_NEAR(f(1).z, 1.0, 1e-6);
    // Oklab mixes red and blue through a purple that is not the RGB midpoint.
    const glm::dvec3 mid = f(0.5);
    EXPECT_GT(mid.x, 0.5);
    EXPECT_GT(mid.z, 0.5);
}

TEST(OpacityFunction, DuplicatesKeepTheLastAndUnsortedPointsAreSorted) {
    OpacityMapSettings o{OpacityPoints{{10, 1.0}, {0, 0.0}, {5, 0.2}, {5, 0.6}}, OpacityInterpolation::linear};
    const OpacityFunction f(o, {0, 10});
    EXPECT_NEAR(f(5), 0.6, 1e-12);
    EXPECT_NEAR(f(2.5), 0.3, 1e-12);
    EXPECT_NEAR(f(7.5), 0.8, 1e-12);
}

TEST(OpacityFunction, MonotoneCubicNeverLeavesItsNeighboursRange) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> value(-100, 100), alpha(-0.5, 1.5);
    for (int trial = 0; trial < 200; ++trial) {
        OpacityMapSettings o;
        o.interpolation = OpacityInterpolation::monotone_cubic;
        const int n = 2 + trial % 9;
        for (int i = 0; i < n; ++i) {
            // Adversarial: duplicates, unsorted, steps, values outside [0,1] (clamped).
            const double v = trial % 3 == 0 ? std::round(value(rng) / 20) * 20 : value(rng);
            o.explicit_points().push_back({v, trial % 4 == 0 ? std::round(alpha(rng)) : alpha(rng)});
        }
        const OpacityFunction f(o, {-100, 100});
        const auto& p = f.points();
        for (std::size_t i = 0; i + 1 < p.size(); ++i) {
            const double lo = std::min(p[i].alpha, p[i + 1].alpha), hi = std::max(p[i].alpha, p[i + 1].alpha);
            for (int k = 0; k <= 50; ++k) {
                const double v = p[i].value + (p[i + 1].value - p[i].value) * k / 50.0;
                const double a = f(v);
                ASSERT_GE(a, lo - 1e-12);
                ASSERT_LE(a, hi + 1e-12);
                ASSERT_GE(a, 0.0);
                ASSERT_LE(a, 1.0);
            }
        }
        EXPECT_GE(f(-1e9), 0.0);
        EXPECT_LE(f(1e9), 1.0);
    }
}

TEST(OpacityFunction, MonotoneCubicPassesThroughItsPoints) {
    OpacityMapSettings o{OpacityPoints{{0, 0}, {1, 0.1}, {2, 0.9}, {3, 1.0}}, OpacityInterpolation::monotone_cubic};
    const OpacityFunction f(o, {0, 3});
    EXPECT_NEAR(f(1), 0.1, 1e-12);
    EXPECT_NEAR(f(2), 0.9, 1e-12);
    EXPECT_LT(f(1.5), 0.9);
    EXPECT_GT(f(1.5), 0.1);
}

TEST(ClassificationTable, MatchesTheExactMapsAndReportsTransparentRanges) {
    ColourMapSettings c{ColourKeys{{0, {0, 0, 0}}, {100, {1, 1, 1}}}, ColourSpace::rgb};
    OpacityMapSettings o{OpacityPoints{{0, 0}, {40, 0}, {60, 0.5}, {100, 0.5}}, OpacityInterpolation::linear};
    const ColourFunction cf(c, {0, 100});
    const OpacityFunction of(o, {0, 100});
    const ClassificationTable t(cf, of, {0, 100});
    for (double v = 0; v <= 100; v += 0.37) {
        EXPECT_NEAR(t.lookup(float(v)).x, cf(v).x, 1e-4);
        EXPECT_NEAR(t.lookup(float(v)).w, of(v), 1e-3);
    }
    EXPECT_TRUE(t.transparent_between(0, 39));
    EXPECT_FALSE(t.transparent_between(0, 41));
    EXPECT_FALSE(t.transparent_between(70, 80));
}

TEST(ClassificationTable, ConstantVolumeRangeDoesNotDivideByZero) {
    ColourMapSettings c;
    OpacityMapSettings o;
    const ClassificationTable t(ColourFunction(c, {5, 5}), OpacityFunction(o, {5, 5}), {5, 5});
    const glm::vec4 e = t.lookup(5.0f);
    EXPECT_TRUE(std::isfinite(e.x) && std::isfinite(e.w));
}

}  // namespace
}  // namespace vs
