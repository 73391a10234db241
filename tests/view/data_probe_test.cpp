// The data probe reads the voxel nearest the point, through the volume's physical space.
#include <gtest/gtest.h>

#include "core/view/data_probe.h"

namespace vs {
namespace {

// 4 x 5 x 6 voxels of spacing (1, 2, 3) holding 100 i + 10 j + k: every value names its voxel.
std::shared_ptr<Volume> indexed_volume() {
    std::vector<float> v;
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 4; ++i) v.push_back(float(100 * i + 10 * j + k));
    return std::make_shared<Volume>(4, 5, 6, glm::dvec3(1, 2, 3), std::move(v), ScalarType::i16, "indexed");
}

TEST(DataProbe, TheValueIsTheNearestVoxels) {
    const auto v = indexed_volume();
    const ProbeSample s = probe_voxel(*v, {2.2, 5.9, 13.6});  // index (2.2, 2.95, 4.53)
    ASSERT_TRUE(s.inside);
    EXPECT_EQ(s.voxel, glm::ivec3(2, 3, 5));
    EXPECT_EQ(s.value, v->at(2, 3, 5));
    EXPECT_EQ(s.value, 235.0f);
}

TEST(DataProbe, FollowsTheOriginAndDirections) {
    const auto v = indexed_volume();
    PhysicalSpace space;
    space.origin = {-50, 10, 0};
    space.directions = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));  // RAS storage
    v->set_physical_space(space);
    // Voxel (3, 1, 2) sits at origin + D * (3, 2, 6) = (-53, 8, 6).
    const ProbeSample s = probe_voxel(*v, {-53.1, 8.2, 6.4});
    ASSERT_TRUE(s.inside);
    EXPECT_EQ(s.voxel, glm::ivec3(3, 1, 2));
    EXPECT_EQ(s.value, 312.0f);
}

TEST(DataProbe, OffTheGridIsOutsideWithNoValue) {
    const auto v = indexed_volume();
    EXPECT_FALSE(probe_voxel(*v, {-0.6, 0, 0}).inside);
    EXPECT_TRUE(probe_voxel(*v, {-0.4, 0, 0}).inside);
    EXPECT_FALSE(probe_voxel(*v, {0, 0, 15.0 + 1.6}).inside);
}

}  // namespace
}  // namespace vs
