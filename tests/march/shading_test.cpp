// The Phong terms of eq. 3 one at a time, two-sidedness, depth cueing and zero gradients.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "core/march/shading.h"

namespace vs {
namespace {

Shader make(double ka, double kd, double ks, double m, bool two_sided, bool cue, double k) {
    return Shader{ka, kd, ks, m, two_sided, cue, k, glm::dvec3(0, 0, 1), 1e-6};
}

const glm::dvec3 kEye(0, 0, 1);

TEST(Shading, AmbientOnly) {
    EXPECT_DOUBLE_EQ(make(0.3, 0, 0, 10, true, false, 1).shade(glm::dvec3(0, 0, -1), kEye, 0.5), 0.3);
}

TEST(Shading, DiffuseFollowsLambert) {
    // gradient pointing away from the light along -z: N = +z... at 60 degrees to L.
    const double angle = M_PI / 3;
    const glm::dvec3 g = -glm::dvec3(std::sin(angle), 0, std::cos(angle)) * 5.0;
    EXPECT_NEAR(make(0, 1, 0, 10, true, false, 1).shade(g, kEye, 0.0), 0.5, 1e-12);
}

TEST(Shading, SpecularUsesHalfVectorPower) {
    const double angle = M_PI / 6;
    const glm::dvec3 n(std::sin(angle), 0, std::cos(angle));
    // E = L = z, so H = z and H.N = cos(30 deg).
    EXPECT_NEAR(make(0, 0, 1, 8, true, false, 1).shade(-n, kEye, 0.0), std::pow(std::cos(angle), 8), 1e-12);
}

TEST(Shading, TwoSidedUsesAbsoluteValueOneSidedClampsAtZero) {
    const glm::dvec3 back(0, 0, 1);  // N = -z faces away from the light
    EXPECT_NEAR(make(0, 1, 0, 1, true, false, 1).shade(back, kEye, 0.0), 1.0, 1e-12);
    EXPECT_NEAR(make(0, 1, 0, 1, false, false, 1).shade(back, kEye, 0.0), 0.0, 1e-12);
}

TEST(Shading, DepthCueDividesByDistancePlusK) {
    const Shader s = make(0.5, 0, 0, 1, true, true, 0.25);
    EXPECT_NEAR(s.shade(glm::dvec3(0, 0, -1), kEye, 0.75), 0.5 / (0.75 + 0.25), 1e-12);
    EXPECT_NEAR(s.shade(glm::dvec3(0, 0, -1), kEye, 0.0), 0.5 / 0.25, 1e-12);
}

TEST(Shading, ZeroGradientGivesAmbientOnlyAndNeverNaN) {
    const Shader s = make(0.2, 0.7, 0.3, 1e6, false, true, 1.0);
    const double v = s.shade(glm::dvec3(0), kEye, 0.5);
    EXPECT_FALSE(std::isnan(v));
    EXPECT_NEAR(v, 0.2 / 1.5, 1e-12);
    const float f = s.shade(glm::vec3(0), glm::vec3(kEye), 0.5f);
    EXPECT_NEAR(f, 0.2 / 1.5, 1e-6);
}

TEST(Shading, OppositeEyeAndLightHaveNoHighlightAndNoNaN) {
    const Shader s = make(0, 0, 1, 10, true, false, 1);
    const double v = s.shade(glm::dvec3(0, 0, -1), glm::dvec3(0, 0, -1), 0.0);
    EXPECT_FALSE(std::isnan(v));
    EXPECT_EQ(v, 0.0);
}

TEST(Shading, HugeExponentStaysFinite) {
    const Shader s = make(0, 0, 1, 1e6, true, false, 1);
    const double v = s.shade(glm::dvec3(0.3, 0.1, -1), kEye, 0.0);
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
}

// The lane version the cache fill uses, in float over several blocks of lanes, against the
// one-sample shade in double, for each combination of the terms that are skipped or special.
TEST(Shading, LanesMatchOneSampleShadeInDouble) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f), d(-0.1f, 1.1f);
    constexpr int n = 37;
    float gx[n], gy[n], gz[n], depth[n], out[n];
    for (int j = 0; j < n; ++j) {
        gx[j] = u(rng);
        gy[j] = u(rng);
        gz[j] = u(rng);
        depth[j] = d(rng);
    }
    gx[3] = gy[3] = gz[3] = 0.0f;   // no normal: ambient only
    gx[5] = 1e-8f, gy[5] = gz[5] = 0.0f;  // below min_gradient
    const glm::dvec3 eye = glm::normalize(glm::dvec3(0.3, -0.2, 1.0));
    for (const bool two_sided : {true, false})
        for (const bool cue : {true, false})
            for (const double m : {0.0, 1.0, 10.0, 2.5})
                for (const glm::dvec2 kdks : {glm::dvec2(0.7, 0.2), glm::dvec2(0.0, 0.2), glm::dvec2(0.7, 0.0)}) {
                    Shader s{0.1, kdks.x, kdks.y, m, two_sided, cue, 0.5, glm::normalize(glm::dvec3(0.2, 0.4, 1.0)),
                             1e-6};
                    s.shade_lanes(gx, gy, gz, depth, glm::vec3(eye), out, n);
                    for (int j = 0; j < n; ++j) {
                        const double want = s.shade(glm::dvec3(gx[j], gy[j], gz[j]), eye, double(depth[j]));
                        EXPECT_NEAR(out[j], want, 2e-5 * (1.0 + want))
                            << "lane " << j << " two_sided " << two_sided << " cue " << cue << " m " << m << " kd "
                            << kdks.x << " ks " << kdks.y;
                    }
                }
}

}  // namespace
}  // namespace vs
