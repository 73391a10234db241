// chunk_value_range (the vector gathers) against the union of the blocks' ranges, sample by sample.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "core/march/chunk_range.h"

namespace vs {
namespace {

// A 37 x 21 x 13 volume of random values: blocks of 8 with partial ones at every far face.
Volume random_volume(std::mt19937& rng) {
    const int nx = 37, ny = 21, nz = 13;
    std::uniform_real_distribution<float> u(-5.0f, 5.0f);
    std::vector<float> v(std::size_t(nx) * ny * nz);
    for (float& x : v) x = u(rng);
    return Volume(nx, ny, nz, glm::dvec3(1.0), std::move(v), ScalarType::f32, "random");
}

TEST(ChunkValueRange, IsTheUnionOfEverySamplesBlockRange) {
    std::mt19937 rng(7);
    const Volume volume = random_volume(rng);
    const BlockRanges ranges(volume);
    // Positions inside the grid and up to a block outside it on every side (clamped).
    std::uniform_real_distribution<float> ux(-9.0f, 46.0f), uy(-9.0f, 30.0f), uz(-9.0f, 22.0f);
    constexpr int kLanes = RaySampler::kLanes;
    for (int trial = 0; trial < 2000; ++trial) {
        const int n = 1 + trial % kLanes;  // every chunk length, short ones included
        alignas(64) float qx[kLanes], qy[kLanes], qz[kLanes];
        // A straight run of samples, as a ray's, or scattered ones.
        const bool run = trial % 2 == 0;
        const float x0 = ux(rng), y0 = uy(rng), z0 = uz(rng);
        for (int j = 0; j < kLanes; ++j) {
            qx[j] = run ? x0 + 0.5f * j : ux(rng);
            qy[j] = run ? y0 + 0.3f * j : uy(rng);
            qz[j] = run ? z0 - 0.2f * j : uz(rng);
        }
        // Lanes past n hold values far from the samples': they must not count.
        for (int j = n; j < kLanes; ++j) qx[j] = qy[j] = qz[j] = 1e6f;
        float want_lo = std::numeric_limits<float>::infinity(), want_hi = -want_lo;
        for (int j = 0; j < n; ++j) {
            const int b = ranges.index_of(qx[j], qy[j], qz[j]);
            want_lo = std::min(want_lo, ranges.span(std::size_t(b)).lo);
            want_hi = std::max(want_hi, ranges.span(std::size_t(b)).hi);
        }
        float lo = 0.0f, hi = 0.0f;
        chunk_value_range(ranges, qx, qy, qz, n, lo, hi);
        ASSERT_EQ(lo, want_lo) << "trial " << trial << ", n " << n;
        ASSERT_EQ(hi, want_hi) << "trial " << trial << ", n " << n;
    }
}

}  // namespace
}  // namespace vs
