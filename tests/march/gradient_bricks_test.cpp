// The bricked on-the-fly fetch against the unbricked one: bit-identical values and gradients, for every element type and brick cuts.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "core/march/gradient_volume.h"
#include "core/volume/volume.h"
#include "core/volume/voxel_bricks.h"
#include "test_support.h"

namespace vs {
namespace {

constexpr int B = VoxelBricks::kBrick;
constexpr int L = GradientVolume::kLanes;


// Random points over the box and beyond (clamped), plus points in the last cells and on
// brick boundaries.
std::vector<glm::vec3> points(glm::ivec3 n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-0.1f, 1.1f), frac(0.0f, 1.0f);
    const glm::vec3 hi = glm::vec3(n) - 1.0f;
    std::vector<glm::vec3> out;
    for (int i = 0; i < 2000; ++i) out.emplace_back(u(rng) * hi.x, u(rng) * hi.y, u(rng) * hi.z);
    for (int i = 0; i < 200; ++i) {
        // the last interior and border cells, and cells either side of a brick cut
        auto near_end = [&](float h) { return std::max(0.0f, h - 3.0f * frac(rng)); };
        out.emplace_back(near_end(hi.x), near_end(hi.y), near_end(hi.z));
        auto at_cut = [&](float h) { return std::clamp(float(B) - 1.0f + 2.0f * frac(rng), 0.0f, h); };
        out.emplace_back(at_cut(hi.x), at_cut(hi.y), at_cut(hi.z));
    }
    out.push_back(hi);
    out.push_back(glm::vec3(0.0f));
    return out;
}

template <class T>
void expect_bit_identical(glm::ivec3 n) {
    SCOPED_TRACE(::testing::Message() << storage_type_name(storage_type_of<T>()) << " " << n.x << "x" << n.y << "x" << n.z);
    const Volume volume = testing::random_typed_volume<T>(n, 5);
    auto bricks = std::make_shared<const VoxelBricks>(VoxelBricks::build(volume.voxels(), n));
    const GradientVolume plain(volume, GradientMethod::central, GradientStorage::on_the_fly);
    const GradientVolume bricked(volume, GradientMethod::central, GradientStorage::on_the_fly, bricks);
    ASSERT_EQ(bricked.bricks(), bricks.get());
    const std::vector<glm::vec3> ps = points(n, 13);
    std::size_t mismatches = 0;
    for (std::size_t p0 = 0; p0 < ps.size(); p0 += L) {
        const int m = int(std::min<std::size_t>(L, ps.size() - p0));
        float qx[L], qy[L], qz[L], a[4][L], b[4][L];
        for (int j = 0; j < m; ++j) qx[j] = ps[p0 + j].x, qy[j] = ps[p0 + j].y, qz[j] = ps[p0 + j].z;
        plain.sample_lanes(qx, qy, qz, m, a[0], a[1], a[2], a[3]);
        bricked.sample_lanes(qx, qy, qz, m, b[0], b[1], b[2], b[3]);
        for (int j = 0; j < m; ++j) {
            for (int k = 0; k < 4; ++k) {
                EXPECT_EQ(a[k][j], b[k][j]) << "component " << k << " at " << qx[j] << " " << qy[j] << " " << qz[j];
                mismatches += a[k][j] != b[k][j];
            }
            const glm::vec4 one = plain.sample<float>(ps[p0 + j]), two = bricked.sample<float>(ps[p0 + j]);
            for (int k = 0; k < 4; ++k) EXPECT_EQ(one[k], two[k]);
        }
        if (mismatches > 20) FAIL() << "stopping after 20 mismatches";
    }
}

template <class T>
void expect_every_size() {
    for (const glm::ivec3 n : {glm::ivec3(B + 7, B - 5, 2 * B + 3), glm::ivec3(1, 1, 3 * B + 1), glm::ivec3(B, B, B),
                               glm::ivec3(B + 1, B + 2, B + 3), glm::ivec3(6, 5, 4), glm::ivec3(2 * B + 9, 3, B + 4)})
        expect_bit_identical<T>(n);
}

TEST(GradientBricks, BitIdenticalToTheLinearVoxelsU8) { expect_every_size<std::uint8_t>(); }
TEST(GradientBricks, BitIdenticalToTheLinearVoxelsI8) { expect_every_size<std::int8_t>(); }
TEST(GradientBricks, BitIdenticalToTheLinearVoxelsU16) { expect_every_size<std::uint16_t>(); }
TEST(GradientBricks, BitIdenticalToTheLinearVoxelsI16) { expect_every_size<std::int16_t>(); }
TEST(GradientBricks, BitIdenticalToTheLinearVoxelsF32) { expect_every_size<float>(); }

TEST(GradientBricks, SobelAndCellsIgnoreTheBricks) {
    const Volume volume = testing::random_typed_volume<std::uint16_t>({20, 20, 20}, 2);
    auto bricks = std::make_shared<const VoxelBricks>(VoxelBricks::build(volume.voxels(), volume.dims()));
    EXPECT_EQ(GradientVolume(volume, GradientMethod::sobel, GradientStorage::on_the_fly, bricks).bricks(), nullptr);
    EXPECT_EQ(GradientVolume(volume, GradientMethod::central, GradientStorage::cells, bricks).bricks(), nullptr);
}

TEST(GradientBricks, RefusesBricksOfAnotherVolume) {
    const Volume volume = testing::random_typed_volume<std::uint16_t>({20, 20, 20}, 2);
    const Volume other = testing::random_typed_volume<std::uint8_t>({20, 20, 20}, 2);
    auto bricks = std::make_shared<const VoxelBricks>(VoxelBricks::build(other.voxels(), other.dims()));
    EXPECT_THROW(GradientVolume(volume, GradientMethod::central, GradientStorage::on_the_fly, bricks),
                 std::invalid_argument);
}

}  // namespace
}  // namespace vs
