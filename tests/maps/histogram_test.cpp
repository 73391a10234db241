// Histogram counts on a known volume and their log scaling for the opacity plot.
#include <gtest/gtest.h>

#include <cmath>

#include "core/maps/histogram_log.h"
#include "core/volume/volume.h"

namespace vs {
namespace {

TEST(Histogram, CountsAKnownVolume) {
    // Value v occurs v + 1 times for v = 0..3, so 10 voxels over the range [0, 3].
    std::vector<float> values;
    for (int v = 0; v < 4; ++v) values.insert(values.end(), std::size_t(v + 1), float(v));
    const Volume vol(10, 1, 1, glm::dvec3(1), values, ScalarType::f32, "known");
    EXPECT_EQ(vol.histogram(4), (std::vector<std::uint64_t>{1, 2, 3, 4}));
    // Two bins: [0, 1.5) holds 0 and 1, [1.5, 3] holds 2 and 3 (the maximum lands in the last bin).
    EXPECT_EQ(vol.histogram(2), (std::vector<std::uint64_t>{3, 7}));
    // Asking again returns the cached counts, equal to the first answer.
    EXPECT_EQ(vol.histogram(4), (std::vector<std::uint64_t>{1, 2, 3, 4}));
}

TEST(Histogram, LogScaleLiftsSmallBinsAndKeepsZeroAtZero) {
    const std::vector<float> h = log_histogram({0, 1, 9, 999999});
    ASSERT_EQ(h.size(), 4u);
    EXPECT_EQ(h[0], 0.0f);
    EXPECT_FLOAT_EQ(h[3], 1.0f);
    EXPECT_NEAR(h[2], std::log(10.0) / std::log(1e6), 1e-6);  // a third of the height, not 1e-5
    EXPECT_GT(h[1], 0.0f);
    EXPECT_EQ(log_histogram({0, 0}), (std::vector<float>{0, 0}));
    EXPECT_TRUE(log_histogram({}).empty());
}

}  // namespace
}  // namespace vs
