// The half-resolution volume of the progressive preview: 2x2x2 means at the groups' centres.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "core/volume/half_resolution.h"

namespace vs {
namespace {

// f = 2i + 3j + 5k + 1 on an n.x x n.y x n.z grid of u16 voxels.
std::shared_ptr<Volume> linear_field(glm::ivec3 n) {
    VoxelStorage voxels = VoxelStorage::allocate(StorageType::u16, std::size_t(n.x) * n.y * n.z);
    auto* v = voxels.mutable_as<std::uint16_t>();
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) v[(std::size_t(k) * n.y + j) * n.x + i] = std::uint16_t(2 * i + 3 * j + 5 * k + 1);
    return std::make_shared<Volume>(n.x, n.y, n.z, glm::dvec3(0.5, 1, 2), std::move(voxels), ScalarType::u16,
                                    "ramp");
}

TEST(HalfResolution, EachVoxelIsTheMeanOfItsGroupAtTheGroupsCentre) {
    const auto fine = linear_field({6, 5, 4});  // y odd: its last group is one fine voxel
    const auto coarse = half_resolution(*fine);
    EXPECT_EQ(coarse->dims(), glm::ivec3(3, 3, 2));
    EXPECT_EQ(coarse->spacing(), glm::dvec3(1, 2, 4));
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                // A linear field's mean over a group is its value at the group's centre.
                const double y = j < 2 ? 2 * j + 0.5 : 4.0;
                EXPECT_FLOAT_EQ(coarse->at(i, j, k), float(2 * (2 * i + 0.5) + 3 * y + 5 * (2 * k + 0.5) + 1))
                    << i << " " << j << " " << k;
            }
    EXPECT_FLOAT_EQ(coarse->range().min, coarse->at(0, 0, 0));
    EXPECT_FLOAT_EQ(coarse->range().max, coarse->at(2, 2, 1));
}

TEST(HalfResolution, RefusesAnAxisOfOneVoxel) {
    EXPECT_THROW(half_resolution(*linear_field({4, 1, 4})), std::invalid_argument);
}

}  // namespace
}  // namespace vs
