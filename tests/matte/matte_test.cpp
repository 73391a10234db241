// The seed matte and cut-away against numerical line integrals, desaturation and edge cases.
#include <gtest/gtest.h>

#include <functional>

#include "core/matte/matte.h"
#include "matte_slab.h"

namespace vs {
namespace {

// The slab (matte_slab.h): a pixel reads 1 - T with T = exp(sum ln(1 - clamp(gamma a0)) dt / dt0).
constexpr double kA0 = testing::kSlabA0;
const glm::dvec3 kSeed = testing::kSlabSeed;
using testing::slab;
Scene matte_scene(bool cache) { return testing::slab_matte_scene(cache); }

// 1 - T along the ray of pixel (px, py) for the matte weight b(p), integrated finely.
double line_integral(int px, int py, const std::function<double(glm::dvec3)>& gamma) {
    const double x = 15.5 + (px + 0.5 - 16), z = 15.5 - (py + 0.5 - 16);
    const int n = 200000;
    const double length = 63.0, dt = length / n;
    double log_t = 0.0;
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 p(x, (i + 0.5) * dt, z);
        log_t += std::log(1.0 - std::clamp(gamma(p) * kA0, 0.0, 1.0)) * dt;
    }
    return 1.0 - std::exp(log_t);
}

double gamma_of(const Scene& s, double b) { return s.matte.mn + (s.matte.mx - s.matte.mn) * b; }

class MatteIntegral : public ::testing::TestWithParam<bool> {};

TEST_P(MatteIntegral, PixelsAtSeveralDistancesMatchTheLineIntegral) {
    const Scene s = matte_scene(GetParam());
    const Image im = render_once(s, slab()).image;
    for (int dx : {0, 3, 6, 9, 12}) {
        const double expected = line_integral(16 + dx, 16, [&](glm::dvec3 p) {
            return gamma_of(s, seed_falloff(glm::length(p - kSeed), 10.0));
        });
        EXPECT_NEAR(im.at(16 + dx, 16).x, expected, 2e-3) << "dx " << dx;
    }
}

TEST_P(MatteIntegral, CutAwayLeavesTheHemisphereBehindThePlanePlusTheRamp) {
    Scene s = matte_scene(GetParam());
    s.cut.enabled = true;
    s.cut.normal = {0, 1, 0};
    s.cut.r_cut = 3.0;
    const Image im = render_once(s, slab()).image;
    for (int dx : {0, 4, 8}) {
        const double expected = line_integral(16 + dx, 16, [&](glm::dvec3 p) {
            const double delta = p.y - kSeed.y;
            const double cut = delta < 0 ? seed_falloff(-delta, 3.0) : 1.0;
            return gamma_of(s, seed_falloff(glm::length(p - kSeed), 10.0) * cut);
        });
        EXPECT_NEAR(im.at(16 + dx, 16).x, expected, 2e-3) << "dx " << dx;
    }
}

TEST_P(MatteIntegral, SelectiveCutAppliesOnlyInsideItsValueRange) {
    Scene inside = matte_scene(GetParam());
    inside.cut.enabled = true;
    inside.cut.r_cut = 3.0;
    inside.cut.values = std::array<double, 2>{0.5, 1.5};  // V = 1 is cut
    Scene outside = inside;
    outside.cut.values = std::array<double, 2>{2.0, 3.0};  // V = 1 is kept
    Scene plain = inside;
    plain.cut.enabled = false;
    Scene full_cut = inside;
    full_cut.cut.values.reset();
    EXPECT_NEAR(render_once(inside, slab()).image.at(16, 16).x, render_once(full_cut, slab()).image.at(16, 16).x, 1e-6);
    EXPECT_NEAR(render_once(outside, slab()).image.at(16, 16).x, render_once(plain, slab()).image.at(16, 16).x, 1e-6);
    EXPECT_LT(render_once(inside, slab()).image.at(16, 16).x, render_once(outside, slab()).image.at(16, 16).x - 0.01);
}

INSTANTIATE_TEST_SUITE_P(FreshAndCached, MatteIntegral, ::testing::Bool());

TEST(Desaturation, PureRedOutsideTheSeedBecomesRec709Grey) {
    Scene s = matte_scene(true);
    s.colour_map.explicit_keys() = {{0, {1, 0, 0}}, {2, {1, 0, 0}}};
    s.matte.enhance_opacity = false;
    s.matte.desaturate = true;
    s.matte.seeds = {{{16, 31.5, 15}, 4.0}};
    const Image im = render_once(s, slab()).image;
    const double a = 1 - std::pow(1 - kA0, 63.0);
    const glm::vec3 far = im.at(2, 2);
    EXPECT_NEAR(far.x, 0.2126 * a, 1e-4);
    EXPECT_NEAR(far.y, 0.2126 * a, 1e-4);
    EXPECT_NEAR(far.z, 0.2126 * a, 1e-4);
    const glm::vec3 centre = im.at(16, 16);
    EXPECT_GT(centre.x, centre.y + 0.01);  // red survives near the seed
    EXPECT_NEAR(centre.y, centre.z, 1e-6);
}

double centre_pixel(Scene s) { return render_once(s, slab()).image.at(16, 16).x; }

TEST(MatteEdgeCases, RadiusZeroIsNoSeedAndInfiniteRadiusIsEverywhere) {
    Scene none = matte_scene(true);
    none.matte.seeds.clear();
    Scene zero = matte_scene(true);
    zero.matte.seeds[0].radius = 0.0;
    EXPECT_NEAR(centre_pixel(zero), centre_pixel(none), 1e-6);
    EXPECT_NEAR(centre_pixel(none), 1 - std::pow(1 - 0.2 * kA0, 63.0), 1e-4);  // gamma = mn
    Scene inf = matte_scene(true);
    inf.matte.seeds[0].radius = kInf;
    EXPECT_NEAR(centre_pixel(inf), 1 - std::pow(1 - 1.6 * kA0, 63.0), 1e-4);  // gamma = mx
}

TEST(MatteEdgeCases, CutWithZeroRampAndPlaneParallelToRaysStayFinite) {
    Scene s = matte_scene(true);
    s.cut.enabled = true;
    s.cut.r_cut = 0.0;  // in front of the plane everything is cut at once
    const double hard = centre_pixel(s);
    EXPECT_TRUE(std::isfinite(hard));
    EXPECT_NEAR(hard, line_integral(16, 16, [&](glm::dvec3 p) {
                    return gamma_of(s, p.y < kSeed.y ? 0.0 : seed_falloff(glm::length(p - kSeed), 10.0));
                }), 2e-3);
    s.cut.normal = {1, 0, 0};  // parallel to the rays: the x < seed half of the sphere is cut
    s.cut.r_cut = 2.0;
    const Image im = render_once(s, slab()).image;
    EXPECT_TRUE(testing::finite_pixels(im));
    EXPECT_LT(im.at(12, 16).x, im.at(20, 16).x - 0.01);
}

TEST(MatteEdgeCases, SeedOutsideTheVolumeAndEqualMnMxChangeNothing) {
    Scene none = matte_scene(true);
    none.matte.seeds.clear();
    Scene outside = matte_scene(true);
    outside.matte.seeds[0].position = {500, -300, 200};
    EXPECT_NEAR(centre_pixel(outside), centre_pixel(none), 1e-6);
    Scene equal = matte_scene(true);
    equal.matte.mn = equal.matte.mx = 0.7;
    Scene equal_none = equal;
    equal_none.matte.seeds.clear();
    EXPECT_NEAR(centre_pixel(equal), centre_pixel(equal_none), 1e-6);
}

TEST(MatteEdgeCases, MnAboveMxInvertsAndHugeMxIsClamped) {
    Scene inverted = matte_scene(true);
    inverted.matte.mn = 1.0;
    inverted.matte.mx = 0.1;
    const Image im = render_once(inverted, slab()).image;
    EXPECT_LT(im.at(16, 16).x, im.at(2, 2).x - 0.01);
    Scene huge = matte_scene(true);
    huge.matte.mx = 50.0;
    huge.opacity_map = testing::constant_opacity(0.5);
    const Image h = render_once(huge, slab()).image;
    EXPECT_TRUE(testing::finite_pixels(h));
    for (const auto& p : h.pixels) EXPECT_LE(p.x, 1.0f + 1e-6f);
    EXPECT_NEAR(h.at(16, 16).x, 1.0, 1e-4);  // gamma a0 = 25 clamps to 1: opaque
}

}  // namespace
}  // namespace vs
