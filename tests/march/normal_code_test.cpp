// The octahedral normal code: its direction error, the reserved "no normal" code, and the edges of the square.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/march/normal_code.h"

namespace vs {
namespace {

// The angle in degrees between a normal and the decode of its code (N = -gradient).
double round_trip_degrees(glm::vec3 n) {
    const float gx = -n.x, gy = -n.y, gz = -n.z;
    std::uint16_t code;
    normal_code::encode(&gx, &gy, &gz, 0.0f, 1, &code);
    EXPECT_NE(code, normal_code::kNone);
    float x, y, z;
    normal_code::decode(&code, 1, &x, &y, &z);
    const double c = std::clamp(double(glm::dot(glm::dvec3(n), glm::dvec3(x, y, z))), -1.0, 1.0);
    return std::acos(c) * 180.0 / M_PI;
}

// Over random directions (both hemispheres) the decoded normal is within 1 degree (measured:
// mean 0.34, max 0.94, as Cigolle et al. report for 16-bit octahedral codes rounded to the
// nearest node); a broken fold or a swapped axis shows as tens of degrees.
TEST(NormalCode, RoundTripIsWithinOneDegree) {
    std::mt19937 rng(5);
    std::normal_distribution<float> g(0.0f, 1.0f);
    double worst = 0.0, sum = 0.0;
    constexpr int kTrials = 200000;
    for (int i = 0; i < kTrials; ++i) {
        const glm::vec3 n = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
        const double e = round_trip_degrees(n);
        worst = std::max(worst, e);
        sum += e;
    }
    std::cout << "normal code error: mean " << sum / kTrials << " max " << worst << " degrees\n";
    EXPECT_LT(worst, 1.0);
    EXPECT_LT(sum / kTrials, 0.4);
}

TEST(NormalCode, AxesAndBothPolesSurvive) {
    for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                              glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)})
        EXPECT_LT(round_trip_degrees(n), 0.5) << n.x << " " << n.y << " " << n.z;
}

TEST(NormalCode, NoGradientIsTheReservedCodeAndNothingElseIs) {
    // Zero, and below min_gradient, give kNone; just above it a real code.
    const float gx[3] = {0.0f, 0.5e-3f, 2e-3f}, gy[3] = {0.0f, 0.0f, 0.0f}, gz[3] = {0.0f, 0.0f, 0.0f};
    std::uint16_t code[3];
    normal_code::encode(gx, gy, gz, 1e-3f, 3, code);
    EXPECT_EQ(code[0], normal_code::kNone);
    EXPECT_EQ(code[1], normal_code::kNone);
    EXPECT_NE(code[2], normal_code::kNone);
    // Gradients whose squares overflow a float (data ranges near 1e30) still have normals.
    const float bx = 3e25f, by = -2e25f, bz = 1e25f;
    std::uint16_t big;
    normal_code::encode(&bx, &by, &bz, 1e20f, 1, &big);
    ASSERT_NE(big, normal_code::kNone);
    float nx, ny, nz;
    normal_code::decode(&big, 1, &nx, &ny, &nz);
    EXPECT_NEAR(nx * 3 - ny * 2 + nz, -std::sqrt(14.0f), 0.01f) << "N = -gradient / |gradient|";
    // The reserved corner (u = v = 1) is the lower pole; a normal there gets the opposite corner.
    const float px = 0.0f, py = 0.0f, pz = 1.0f;  // N = (0, 0, -1)
    std::uint16_t pole;
    normal_code::encode(&px, &py, &pz, 0.0f, 1, &pole);
    EXPECT_NE(pole, normal_code::kNone);
    // Normals near the lower pole toward +x, +y: the region that rounds to the reserved corner.
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0.0f, 0.01f);
    for (int i = 0; i < 1000; ++i) {
        const float x = -u(rng), y = -u(rng), z = 1.0f;
        std::uint16_t c;
        normal_code::encode(&x, &y, &z, 0.0f, 1, &c);
        EXPECT_NE(c, normal_code::kNone);
    }
}

// Every code decodes to a unit vector, and encoding the decode of a code gives the code back
// (each node is its own nearest node), except the corners, which all stand for one normal.
TEST(NormalCode, EveryCodeDecodesToAUnitVectorAndEncodesBack) {
    std::vector<std::uint16_t> codes(normal_code::kCodes), back(normal_code::kCodes);
    for (int c = 0; c < normal_code::kCodes; ++c) codes[std::size_t(c)] = std::uint16_t(c);
    std::vector<float> x(normal_code::kCodes), y(normal_code::kCodes), z(normal_code::kCodes);
    normal_code::decode(codes.data(), normal_code::kCodes, x.data(), y.data(), z.data());
    for (int c = 0; c < normal_code::kCodes; ++c) {
        const std::size_t i = std::size_t(c);
        ASSERT_NEAR(x[i] * x[i] + y[i] * y[i] + z[i] * z[i], 1.0f, 1e-5f) << c;
        x[i] = -x[i], y[i] = -y[i], z[i] = -z[i];  // as gradients
    }
    normal_code::encode(x.data(), y.data(), z.data(), 0.0f, normal_code::kCodes, back.data());
    int mismatched = 0;
    for (int c = 0; c < normal_code::kCodes; ++c) {
        const int u = c & 255, v = c >> 8;
        const bool corner = (u == 0 || u == 255) && (v == 0 || v == 255);
        // On the square's edges the two folded halves meet: a node and its mirror are the same
        // normal, so either code may come back.
        const bool edge = u == 0 || u == 255 || v == 0 || v == 255;
        if (!corner && !edge && back[std::size_t(c)] != c) ++mismatched;
    }
    EXPECT_EQ(mismatched, 0);
}

}  // namespace
}  // namespace vs
