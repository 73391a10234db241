// A seeded sweep over 500 parameter sets, extremes included: only finite pixels within bounds.
#include <gtest/gtest.h>

#include <random>

#include "core/scene_file/scene_json.h"
#include "core/march/shading.h"
#include "test_support.h"

namespace vs {
namespace {

TEST(StabilitySweep, FiveHundredRandomScenesGiveFinitePixelsInRange) {
    std::mt19937 rng(20261213);
    auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
    const std::vector<VolumePtr> volumes = {
        make_uniform_phantom({6, 6, 6}, 2.0f),  // constant: degenerate value range
        make_sphere_phantom({9, 9, 9}), make_marschner_lobb_phantom({10, 10, 10}),
        make_uniform_phantom({1, 1, 7}, 1.0f), make_sphere_phantom({1, 8, 8}),
        std::make_shared<Volume>(4, 4, 4, glm::dvec3(0.01, 1, 50), std::vector<float>(64, 0.5f),
                                 ScalarType::f32, "anisotropic")};
    for (int trial = 0; trial < 500; ++trial) {
        Scene s;
        const VolumePtr& volume = volumes[std::size_t(pick(int(volumes.size())))];
        s.image.width = 1 + pick(12);
        s.image.height = 1 + pick(12);
        s.image.background = {uni(0, 1), uni(0, 1), uni(0, 1)};
        s.camera.projection = pick(2) ? Projection::perspective : Projection::orthographic;
        s.camera.eye_dir = {uni(-1, 1), uni(-1, 1), uni(-1, 1) + 1e-3};
        s.camera.up = glm::cross(s.camera.eye_dir, glm::dvec3(uni(-1, 1), 1, uni(-1, 1)));
        if (glm::length(glm::cross(glm::normalize(s.camera.eye_dir), s.camera.up)) < 1e-6) s.camera.up = {1, 0, 0};
        if (pick(4) == 0) s.camera.distance = uni(0.01, 5);  // often inside the volume
        s.camera.fov_y_deg = uni(0.1, 170);
        const double steps[] = {kMinStep, 0.01, 0.3, 1.0, 7.0, 1e4};
        s.sampling.step = pick(3) ? uni(0.1, 2) : steps[pick(6)];
        // 15000 voxel steps deep: tiny steps there would be minutes of honest work, not a test.
        if (volume->name() == "anisotropic") s.sampling.step = std::max(s.sampling.step, 1.0);
        s.sampling.value_bits = pick(2) ? 8 : 16;
        s.sampling.gradient = pick(2) ? GradientMethod::sobel : GradientMethod::central;
        s.lighting = {uni(0, 1), uni(0, 1), uni(0, 1), pick(3) ? uni(0, 100) : 1e6,
                      {uni(-1, 1), uni(-1, 1), 1}, pick(2) == 0, pick(2) == 0, pick(3) ? uni(0.01, 2) : 0.01};
        const double a0 = pick(3) ? uni(0, 1) : double(pick(2));
        s.opacity_map = {OpacityPoints{{-1, 0}, {0.5, a0}, {2, a0 * uni(0, 1)}},
                         pick(2) ? OpacityInterpolation::linear : OpacityInterpolation::monotone_cubic};
        s.colour_map.explicit_keys() = {{0, {uni(0, 1), uni(0, 1), uni(0, 1)}}, {1, {uni(0, 1), uni(0, 1), uni(0, 1)}}};
        s.matte.enabled = pick(2);
        s.matte.mn = pick(3) ? uni(0, 1) : 2.0;  // sometimes mn > mx
        s.matte.mx = pick(3) ? uni(0, 2) : 50.0;
        s.matte.enhance_opacity = pick(2);
        s.matte.desaturate = pick(2);
        const double radii[] = {0.0, 1e-9, uni(0.1, 10), kInf};
        for (int k = pick(3); k > 0; --k) s.matte.seeds.push_back({{uni(-3, 12), uni(-3, 12), uni(-3, 12)}, radii[pick(4)]});
        s.cut.enabled = pick(2);
        s.cut.normal = {uni(-1, 1), uni(-1, 1), 1};
        s.cut.r_cut = pick(3) ? uni(0, 5) : 0.0;
        if (pick(3) == 0) s.cut.values = std::array<double, 2>{uni(-1, 1), uni(0, 2)};
        s.render.cache = pick(2);
        s.render.ert = pick(2) ? 0.0 : uni(0, 0.5);
        s.render.progressive = pick(2);
        ASSERT_NO_THROW(validate_scene(s)) << "trial " << trial;
        const Image im = render_once(s, volume).image;
        const LightingSettings& l = s.lighting;
        const double max_s = (l.ka + l.kd + l.ks) / (l.depth_cue ? l.k : 1.0);
        const double bound = std::max(max_s, 1.0) * (1 + 1e-4);
        for (const auto& p : im.pixels) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(p[c])) << "trial " << trial;
                ASSERT_GE(p[c], 0.0f) << "trial " << trial;
                ASSERT_LE(p[c], bound) << "trial " << trial;
            }
        }
    }
}

}  // namespace
}  // namespace vs
