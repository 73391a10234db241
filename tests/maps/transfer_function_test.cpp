// Colour keys and opacity points: interpolation, Oklab, and monotone cubic staying in range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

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

// A table over [0, 100] opaque in two narrow bands and at the top end, transparent elsewhere.
ClassificationTable two_bands_and_the_top() {
    ColourMapSettings c{ColourKeys{{0, {1, 1, 1}}}, ColourSpace::rgb};
    OpacityMapSettings o{OpacityPoints{{0, 0}, {30, 0}, {30.02, 0.5}, {30.04, 0}, {70, 0}, {70.5, 1}, {71, 0},
                                       {99.98, 0}, {100, 1}},
                         OpacityInterpolation::linear};
    return ClassificationTable(c, o, {0, 100});
}

// Values for the transparency tests of that table: its bands' edges, the ends, infinities and
// NaN, and values on and beside entry boundaries, where truncation and the widening meet.
std::vector<float> edge_values(const ClassificationTable& t) {
    constexpr int n = ClassificationTable::kSize;
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> values = {-inf, -1.0f, 0.0f, 29.9f, 30.0f, 30.03f, 69.9f, 70.0f, 99.9f, 100.0f, 130.0f, inf, nan};
    for (int i : {0, 1, 2, n - 4, n - 3, n - 2, n - 1})
        for (float d : {-1e-3f, 0.0f, 1e-3f}) values.push_back(t.index_min() + (float(i) + d) / t.index_scale());
    return values;
}

// transparent_between against its rule read entry by entry: [lo, hi] is transparent when no
// entry from index(lo) - 1 to index(hi) + 2 (within the table) has opacity, index(v) being
// the entry at or below v, the table's ends beyond it, and the low end for NaN.
TEST(ClassificationTable, TransparentBetweenTestsTheWidenedEntriesOfEveryRange) {
    const ClassificationTable t = two_bands_and_the_top();
    constexpr int n = ClassificationTable::kSize;
    auto index = [&](float v) {
        const float x = (v - t.index_min()) * t.index_scale();
        if (std::isnan(x) || x < 0.0f) return 0;
        return x >= float(n - 1) ? n - 1 : int(std::floor(x));
    };
    auto span = [&](float lo, float hi, int& a, int& b) {
        a = std::max(index(lo) - 1, 0);
        b = std::min(index(hi) + 2, n - 1);
    };
    auto by_entries = [&](float lo, float hi) {
        int a, b;
        span(lo, hi, a, b);
        for (int i = a; i <= b; ++i)
            if (t.raw()[4 * i + 3] > 0.0f) return false;
        return true;
    };
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> value(-20.0f, 120.0f);
    std::vector<float> values = edge_values(t);
    for (int i = 0; i < 1000; ++i) values.push_back(value(rng));
    int transparent = 0;
    for (float lo : values)
        for (float hi : values) {
            int a, b;
            span(lo, hi, a, b);
            if (a > b) continue;  // hi below lo: no range
            const bool expected = by_entries(lo, hi);
            ASSERT_EQ(t.transparent_between(lo, hi), expected) << "[" << lo << ", " << hi << "]";
            transparent += expected ? 1 : 0;
        }
    EXPECT_GT(transparent, 1000);  // both answers were tested
}

#if defined(__AVX2__)
// The eight-lane test answers as the scalar one in every lane, NaN, infinities and ranges
// that run backwards included (the walks pass over chunks on its word).
TEST(ClassificationTable, TransparentBetweenEightAnswersAsTheScalarTest) {
    const ClassificationTable t = two_bands_and_the_top();
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> value(-20.0f, 120.0f);
    const std::vector<float> values = edge_values(t);
    std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
    int transparent = 0, lanes = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        alignas(32) float lo[8], hi[8];
        for (int j = 0; j < 8; ++j) {
            // Half the lanes from the listed values, half random; random ranges mostly ordered.
            lo[j] = trial % 2 ? values[pick(rng)] : value(rng);
            hi[j] = trial % 2 ? values[pick(rng)] : lo[j] + 10.0f * float(j) * value(rng) / 120.0f;
        }
        const int mask = t.transparent_between_eight(_mm256_load_ps(lo), _mm256_load_ps(hi));
        for (int j = 0; j < 8; ++j) {
            const bool expected = t.transparent_between(lo[j], hi[j]);
            ASSERT_EQ((mask >> j & 1) != 0, expected) << "lane " << j << ": [" << lo[j] << ", " << hi[j] << "]";
            transparent += expected ? 1 : 0;
            ++lanes;
        }
    }
    EXPECT_GT(transparent, lanes / 10);  // both answers were tested
    EXPECT_LT(transparent, lanes - lanes / 10);
}
#endif

TEST(ClassificationTable, ConstantVolumeRangeDoesNotDivideByZero) {
    ColourMapSettings c;
    OpacityMapSettings o;
    const ClassificationTable t(ColourFunction(c, {5, 5}), OpacityFunction(o, {5, 5}), {5, 5});
    const glm::vec4 e = t.lookup(5.0f);
    EXPECT_TRUE(std::isfinite(e.x) && std::isfinite(e.w));
}

}  // namespace
}  // namespace vs
