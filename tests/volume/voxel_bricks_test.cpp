// VoxelBricks: every stored element (apron included) against the linear voxels, clamped to the edge, for every type and awkward sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <glm/common.hpp>

#include "core/util/cancel.h"
#include "core/volume/voxel_bricks.h"

namespace vs {
namespace {

constexpr int B = VoxelBricks::kBrick, S = VoxelBricks::kSide;

template <class T>
VoxelStorage random_voxels(glm::ivec3 n, unsigned seed) {
    std::mt19937 rng(seed);
    const std::size_t count = std::size_t(n.x) * n.y * n.z;
    VoxelStorage s = VoxelStorage::allocate(storage_type_of<T>(), count);
    T* out = s.mutable_as<T>();
    for (std::size_t i = 0; i < count; ++i) out[i] = T(int(rng() % 251) - 100);
    return s;
}

// Brick b, local element (x, y, z) in 0 .. S-1, is voxel clamp(b * B - 1 + (x, y, z)).
template <class T>
void expect_bricks_match(glm::ivec3 n) {
    SCOPED_TRACE(testing::Message() << n.x << "x" << n.y << "x" << n.z);
    const VoxelStorage voxels = random_voxels<T>(n, 7);
    const VoxelBricks bricks = VoxelBricks::build(voxels, n);
    const glm::ivec3 counts = VoxelBricks::brick_counts(n);
    EXPECT_EQ(counts, (n + B - 1) / B);
    ASSERT_EQ(bricks.bytes(), std::size_t(counts.x) * counts.y * counts.z * VoxelBricks::kBrickElements * sizeof(T));
    const T* linear = voxels.as<T>();
    const T* b = static_cast<const T*>(bricks.data());
    std::size_t mismatches = 0;
    for (int bz = 0; bz < counts.z; ++bz)
        for (int by = 0; by < counts.y; ++by)
            for (int bx = 0; bx < counts.x; ++bx)
                for (int z = 0; z < S; ++z)
                    for (int y = 0; y < S; ++y)
                        for (int x = 0; x < S; ++x) {
                            const glm::ivec3 g = glm::clamp(glm::ivec3(bx, by, bz) * B - 1 + glm::ivec3(x, y, z),
                                                            glm::ivec3(0), n - 1);
                            const T want = linear[(std::size_t(g.z) * n.y + g.y) * n.x + g.x];
                            if (*b++ != want) ++mismatches;
                        }
    EXPECT_EQ(mismatches, 0u);
    // offset() of every voxel finds it.
    const T* base = static_cast<const T*>(bricks.data());
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x)
                if (base[bricks.offset({x, y, z})] != linear[(std::size_t(z) * n.y + y) * n.x + x]) ++mismatches;
    EXPECT_EQ(mismatches, 0u);
}

template <class T>
void expect_every_size() {
    for (const glm::ivec3 n : {glm::ivec3(B + 5, B - 3, 2 * B + 1), glm::ivec3(1, 1, 3 * B + 2), glm::ivec3(4, 5, 6),
                               glm::ivec3(B, B, B), glm::ivec3(B + 1, B + 1, B + 1), glm::ivec3(1, 1, 1)})
        expect_bricks_match<T>(n);
}

TEST(VoxelBricks, EveryElementIsTheClampedLinearVoxelU8) { expect_every_size<std::uint8_t>(); }
TEST(VoxelBricks, EveryElementIsTheClampedLinearVoxelI8) { expect_every_size<std::int8_t>(); }
TEST(VoxelBricks, EveryElementIsTheClampedLinearVoxelU16) { expect_every_size<std::uint16_t>(); }
TEST(VoxelBricks, EveryElementIsTheClampedLinearVoxelI16) { expect_every_size<std::int16_t>(); }
TEST(VoxelBricks, EveryElementIsTheClampedLinearVoxelF32) { expect_every_size<float>(); }

TEST(VoxelBricks, ReportsProgressAndObeysCancel) {
    const glm::ivec3 n(B, B, 3 * B);
    const VoxelStorage voxels = random_voxels<std::uint16_t>(n, 3);
    std::vector<double> seen;
    VoxelBricks::build(voxels, n, {.progress = [&](double f) { seen.push_back(f); }});
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    CancelToken cancel;
    cancel.cancel();
    EXPECT_THROW(VoxelBricks::build(voxels, n, {.cancel = &cancel}), RenderCancelled);
}

TEST(VoxelBricks, RefusesVoxelsThatDoNotMatchTheDimensions) {
    const VoxelStorage voxels = random_voxels<std::uint8_t>({4, 4, 4}, 1);
    EXPECT_THROW(VoxelBricks::build(voxels, {4, 4, 5}), std::invalid_argument);
}

}  // namespace
}  // namespace vs
