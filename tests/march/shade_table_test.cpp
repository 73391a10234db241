// The shade table over normal codes against float Phong shading, and when it is rebuilt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "core/march/shade_table.h"

namespace vs {
namespace {

Camera camera(Projection projection) {
    CameraSettings c;
    c.projection = projection;
    c.target = glm::dvec3(0.0);
    c.eye_dir = glm::normalize(glm::dvec3(0.2, -1.0, 0.3));
    c.up = glm::dvec3(0, 0, 1);
    c.height = 10.0;
    c.distance = 40.0;
    c.fov_y_deg = 40.0;
    return Camera(c, 64, 48, Box{glm::dvec3(-5.0), glm::dvec3(5.0)});
}

Shader shader(double ks, double m, bool two_sided, bool cue) {
    return Shader{0.1, 0.7, ks, m, two_sided, cue, 0.5, glm::normalize(glm::dvec3(0.3, 0.5, 1.0)), 1e-4};
}

// The largest difference between table shading and float shading over random gradients seen
// along the given eye direction, at random depths.
double worst_difference(const Shader& s, const Camera& cam, glm::vec3 eye) {
    ShadeTable table;
    table.prepare(s, cam);
    std::mt19937 rng(3);
    std::normal_distribution<float> g(0.0f, 1.0f);
    std::uniform_real_distribution<float> d(0.0f, 1.0f);
    constexpr int n = 29;
    double worst = 0.0;
    for (int trial = 0; trial < 2000; ++trial) {
        float gx[n], gy[n], gz[n], depth[n], want[n], got[n];
        std::uint16_t code[n];
        for (int j = 0; j < n; ++j) gx[j] = g(rng), gy[j] = g(rng), gz[j] = g(rng), depth[j] = d(rng);
        gx[0] = gy[0] = gz[0] = 0.0f;  // no normal
        s.shade_lanes(gx, gy, gz, depth, eye, want, n);
        normal_code::encode(gx, gy, gz, float(s.min_gradient), n, code);
        table.shade(code, depth, eye, n, got);
        EXPECT_NEAR(got[0], want[0], 1e-6) << "no normal: ambient only";
        for (int j = 0; j < n; ++j) worst = std::max(worst, double(std::abs(got[j] - want[j])));
    }
    return worst;
}

// A normal within 1 degree (0.01745 rad: normal_code_test) moves kd N.L by at most kd 0.01745
// and the highlight by at most ks m 0.01745 (d/dc c^m <= m for c in [0, 1]); divided by d + k
// >= 0.5. Far smaller in the image, where errors of both signs average out.
TEST(ShadeTable, OrthographicTableIsWithinTheNormalCodesBound) {
    for (const bool two_sided : {true, false})
        for (const double m : {1.0, 10.0, 2.5}) {
            const Shader s = shader(0.2, m, two_sided, true);
            const Camera cam = camera(Projection::orthographic);
            const double bound = (0.7 + 0.2 * m) * 0.01745 / 0.5;
            EXPECT_LE(worst_difference(s, cam, glm::vec3(cam.eye_dir())), bound) << "m " << m;
        }
}

// Perspective: each ray has its own E; the highlight is that ray's, not the central one's.
TEST(ShadeTable, PerspectiveHighlightFollowsEachRay) {
    const Shader s = shader(0.4, 10.0, true, false);
    const Camera cam = camera(Projection::perspective);
    const glm::vec3 corner = -glm::vec3(cam.pixel_ray(0.0, 0.0).dir);
    const double bound = (0.7 + 0.4 * 10.0) * 0.01745;
    EXPECT_LE(worst_difference(s, cam, corner), bound);
    // Against a table that took the central E for every ray, the corner's highlight is off by
    // far more: that is what the per-ray highlight avoids.
    ShadeTable table;
    table.prepare(s, cam);
    // N = the corner ray's half vector: its highlight's peak.
    const glm::vec3 h = glm::normalize(corner + glm::vec3(s.light));
    const float g[3] = {-h.x, -h.y, -h.z};
    std::uint16_t code;
    normal_code::encode(&g[0], &g[1], &g[2], 0.0f, 1, &code);
    float at_corner, central_e;
    table.shade(&code, nullptr, corner, 1, &at_corner);
    table.shade(&code, nullptr, glm::vec3(cam.eye_dir()), 1, &central_e);
    EXPECT_GT(std::abs(at_corner - central_e), 0.05);
}

TEST(ShadeTable, RebuiltOnlyForLightingAndViewAndFollowsTheDepthCue) {
    ShadeTable table;
    const Camera cam = camera(Projection::orthographic);
    Shader s = shader(0.2, 10.0, true, true);
    table.prepare(s, cam);
    const ShadeTableKey first = *table.key();
    const float g[3] = {0.3f, -0.8f, 0.2f};
    const float depth = 0.5f;
    std::uint16_t code;
    normal_code::encode(&g[0], &g[1], &g[2], 0.0f, 1, &code);
    float before, after;
    table.shade(&code, &depth, glm::vec3(cam.eye_dir()), 1, &before);
    // The depth cue is not in the table: its k changes the shade, not the key.
    s.k = 2.0;
    table.prepare(s, cam);
    EXPECT_EQ(*table.key(), first);
    table.shade(&code, &depth, glm::vec3(cam.eye_dir()), 1, &after);
    EXPECT_NEAR(after, before * (0.5 + 0.5) / (0.5 + 2.0), 1e-6);
    // Every lighting term and the view direction are.
    s.ka = 0.3;
    table.prepare(s, cam);
    EXPECT_NE(*table.key(), first);
    table.shade(&code, &depth, glm::vec3(cam.eye_dir()), 1, &after);
    EXPECT_NEAR(after, before * 1.0 / 2.5 + 0.2 / 2.5, 1e-6);
}

}  // namespace
}  // namespace vs
