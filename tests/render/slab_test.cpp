// Step independence: a uniform slab gives 1 - (1 - a0)^L in closed form at every step size.
#include <gtest/gtest.h>

#include "test_support.h"

namespace vs {
namespace {

using testing::ambient_scene;
using testing::constant_opacity;

class UniformSlab : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(UniformSlab, MatchesClosedForm) {
    const auto [step, cache] = GetParam();
    // 16 voxels along y: the data box spans 15 voxel steps, rays run along +y through it.
    const VolumePtr v = make_uniform_phantom({8, 16, 8}, 3.0f);
    Scene s = ambient_scene(8, 8);
    s.camera.eye_dir = {0, -1, 0};
    s.camera.up = {0, 0, 1};
    s.camera.height = 6.0;  // every pixel's ray inside the box's x-z extent
    s.sampling.step = step;
    s.render.cache = cache;
    const double a0 = 0.1;
    s.opacity_map = constant_opacity(a0);
    const RenderResult r = render_once(s, v);
    const double expected = 1.0 - std::pow(1.0 - a0, 15.0);
    for (const auto& p : r.image.pixels) {
        ASSERT_NEAR(p.x, expected, 1e-4) << "step " << step;
        ASSERT_NEAR(p.y, expected, 1e-4);
    }
}

INSTANTIATE_TEST_SUITE_P(Steps, UniformSlab,
                         ::testing::Combine(::testing::Values(1.0, 0.5, 0.3, 0.1), ::testing::Bool()));

TEST(UniformSlab, AnisotropicSpacingCountsVoxelStepsOfTheSmallestSpacing) {
    // Spacing (1, 3, 1): 15 cells along y are 45 world units = 45 voxel steps dt0 = 1.
    auto v = std::make_shared<Volume>(8, 16, 8, glm::dvec3(1, 3, 1), std::vector<float>(8 * 16 * 8, 1.0f),
                                      ScalarType::f32, "aniso");
    Scene s = ambient_scene(4, 4);
    s.camera.eye_dir = {0, -1, 0};
    s.camera.height = 6.0;
    s.opacity_map = constant_opacity(0.02);
    const RenderResult r = render_once(s, v);
    EXPECT_NEAR(r.image.at(1, 1).x, 1.0 - std::pow(0.98, 45.0), 1e-4);
}

TEST(UniformSlab, BackgroundShowsThroughByTransmittance) {
    const VolumePtr v = make_uniform_phantom({8, 16, 8}, 1.0f);
    Scene s = ambient_scene(4, 4);
    s.camera.eye_dir = {0, -1, 0};
    s.camera.height = 6.0;
    s.opacity_map = constant_opacity(0.05);
    s.image.background = {0.2, 0.4, 0.6};
    const RenderResult r = render_once(s, v);
    const double t = std::pow(0.95, 15.0);
    EXPECT_NEAR(r.image.at(2, 2).x, (1 - t) + t * 0.2, 1e-4);
    EXPECT_NEAR(r.image.at(2, 2).z, (1 - t) + t * 0.6, 1e-4);
}

}  // namespace
}  // namespace vs
