// The Phong terms of eq. 3 one at a time, two-sidedness, depth cueing and zero gradients.
#include <gtest/gtest.h>

#include <cmath>

#include "core/shading.h"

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

}  // namespace
}  // namespace vs
