// The data probe reads the voxel nearest the point, through the volume's physical space.
#include <gtest/gtest.h>

#include "core/render/picking.h"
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

namespace vs {
namespace {

// The render view's probe: the first visible surface under a pixel, then its nearest voxel.
TEST(DataProbe, InTheRenderViewItReadsTheFirstVisibleSurface) {
    const int n = 32;
    std::vector<float> v(std::size_t(n) * n * n, 0.0f);
    for (int k = 0; k < n; ++k)
        for (int j = 16; j < n; ++j)  // the far half (+y) is solid: 500
            for (int i = 0; i < n; ++i) v[(std::size_t(k) * n + j) * n + i] = 500.0f;
    const VolumePtr half = std::make_shared<Volume>(n, n, n, glm::dvec3(1.0), std::move(v), ScalarType::i16, "half");
    Scene s;
    s.image.width = s.image.height = 32;
    s.camera.eye_dir = {0, -1, 0};  // seen from -y: the solid half's face at j = 16 comes first
    s.camera.up = {0, 0, 1};
    s.opacity_map = {OpacityPoints{{0, 0}, {250, 0}, {260, 1}, {500, 1}}, OpacityInterpolation::linear};
    s.matte.enabled = false;
    const auto p = pick_surface(s, half, 16.0, 16.0);
    ASSERT_TRUE(p.has_value());
    const ProbeSample probe = probe_voxel(*half, *p);
    ASSERT_TRUE(probe.inside);
    EXPECT_NEAR(probe.voxel.y, 16, 1);
    EXPECT_EQ(probe.value, half->at(probe.voxel.x, probe.voxel.y, probe.voxel.z));
}

}  // namespace
}  // namespace vs
