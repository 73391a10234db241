// The cache fill's lane fetch (GradientVolume::sample_lanes) against the one-point sample<float>, with cells and on the fly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/march/gradient_volume.h"
#include "core/volume/volume.h"

namespace vs {
namespace {

Volume random_volume(int nx, int ny, int nz, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(-50.0f, 200.0f);
    std::vector<float> v(std::size_t(nx) * ny * nz);
    for (float& x : v) x = value(rng);
    return Volume(nx, ny, nz, glm::dvec3(1.0, 0.7, 2.0), std::move(v), ScalarType::f32, "random");
}

// Every lane count up to a chunk, points inside, on the border and outside the box: each lane
// equals the one-point fetch.
void expect_lanes_match(const Volume& volume) {
    for (const GradientStorage storage : {GradientStorage::cells, GradientStorage::on_the_fly}) {
        const GradientVolume grad(volume, GradientMethod::central, storage);
        const glm::vec3 hi = glm::vec3(volume.dims()) - 1.0f;
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-0.2f, 1.2f);
        for (int n = 1; n <= GradientVolume::kLanes; ++n) {
            float qx[GradientVolume::kLanes], qy[GradientVolume::kLanes], qz[GradientVolume::kLanes];
            for (int j = 0; j < n; ++j) {
                qx[j] = u(rng) * hi.x;
                qy[j] = u(rng) * hi.y;
                qz[j] = u(rng) * hi.z;
            }
            qx[0] = hi.x;  // exactly on the last voxel
            float v[GradientVolume::kLanes], gx[GradientVolume::kLanes], gy[GradientVolume::kLanes],
                gz[GradientVolume::kLanes];
            grad.sample_lanes(qx, qy, qz, n, v, gx, gy, gz);
            for (int j = 0; j < n; ++j) {
                const glm::vec4 s = grad.sample<float>(glm::vec3(qx[j], qy[j], qz[j]));
                const float tol = 1e-5f * (1.0f + std::abs(s.x));
                EXPECT_NEAR(v[j], s.x, tol) << "n " << n << " lane " << j;
                EXPECT_NEAR(gx[j], s.y, tol) << "n " << n << " lane " << j;
                EXPECT_NEAR(gy[j], s.z, tol) << "n " << n << " lane " << j;
                EXPECT_NEAR(gz[j], s.w, tol) << "n " << n << " lane " << j;
            }
        }
    }
}

TEST(GradientVolumeLanes, MatchOnePointFetch) { expect_lanes_match(random_volume(9, 7, 5, 1)); }

TEST(GradientVolumeLanes, MatchOnSingleVoxelAxes) {
    expect_lanes_match(random_volume(6, 1, 4, 2));
    expect_lanes_match(random_volume(1, 5, 1, 3));
}

TEST(GradientVolumeLanes, NonFinitePointsStayInsideTheBox) {
    for (const GradientStorage storage : {GradientStorage::cells, GradientStorage::on_the_fly}) {
        const Volume volume = random_volume(4, 4, 4, 4);
        const GradientVolume grad(volume, GradientMethod::central, storage);
        const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
        float qx[4] = {nan, inf, -inf, 1.0f}, qy[4] = {1.0f, nan, 2.0f, inf}, qz[4] = {0.5f, 1.0f, nan, -inf};
        float v[4], gx[4], gy[4], gz[4];
        grad.sample_lanes(qx, qy, qz, 4, v, gx, gy, gz);
        for (int j = 0; j < 4; ++j) {
            EXPECT_TRUE(std::isfinite(v[j]) && std::isfinite(gx[j]) && std::isfinite(gy[j]) && std::isfinite(gz[j]))
                << "lane " << j;
            EXPECT_GE(v[j], volume.range().min);
            EXPECT_LE(v[j], volume.range().max);
        }
    }
}

}  // namespace
}  // namespace vs
