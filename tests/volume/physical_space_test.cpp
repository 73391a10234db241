// The grid-to-world map of a volume: round trips, the world box, and refused orientations.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "core/view/camera.h"
#include "core/volume/volume.h"

namespace vs {
namespace {

PhysicalSpace flipped_and_swapped() {
    PhysicalSpace s;
    s.origin = {10.0, -20.0, 5.0};
    // i runs along -y, j along +x, k along -z: a proper axis permutation with flips.
    s.directions = glm::dmat3(glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1));
    s.anatomical = true;
    return s;
}

TEST(PhysicalSpace, WorldAndGridRoundTrip) {
    const PhysicalSpace s = flipped_and_swapped();
    ASSERT_EQ(s.problem(), nullptr);
    const glm::dvec3 g{1.5, -2.0, 7.25};
    const glm::dvec3 w = s.world_from_grid(g);
    EXPECT_NEAR(w.x, 10.0 + -2.0, 1e-12);
    EXPECT_NEAR(w.y, -20.0 - 1.5, 1e-12);
    EXPECT_NEAR(w.z, 5.0 - 7.25, 1e-12);
    const glm::dvec3 back = s.grid_from_world(w);
    EXPECT_NEAR(glm::length(back - g), 0.0, 1e-12);
    const glm::dvec3 d = glm::normalize(glm::dvec3(1, 2, 3));
    EXPECT_NEAR(glm::length(s.grid_direction(s.world_direction(d)) - d), 0.0, 1e-12);
}

TEST(PhysicalSpace, RefusesShearedScaledAndNonFinite) {
    PhysicalSpace s;
    s.directions[1] = glm::normalize(glm::dvec3(0.3, 1.0, 0.0));
    EXPECT_NE(s.problem(), nullptr);
    s = PhysicalSpace{};
    s.directions[2] *= 2.0;
    EXPECT_NE(s.problem(), nullptr);
    s = PhysicalSpace{};
    s.origin.x = std::nan("");
    EXPECT_NE(s.problem(), nullptr);

    Volume v(2, 2, 2, glm::dvec3(1.0), std::vector<float>(8, 0.0f), ScalarType::f32, "v");
    PhysicalSpace sheared;
    sheared.directions[0] = glm::normalize(glm::dvec3(1.0, 0.5, 0.0));
    EXPECT_THROW(v.set_physical_space(sheared), std::invalid_argument);
    EXPECT_TRUE(v.physical_space().is_identity());
}

TEST(PhysicalSpace, WorldBoxHoldsTheTransformedCorners) {
    Volume v(3, 5, 2, glm::dvec3(1.0, 2.0, 4.0), std::vector<float>(30, 0.0f), ScalarType::f32, "v");
    const Box grid = data_box(v);
    const Box same = world_box(v);
    EXPECT_EQ(same.lo, grid.lo);
    EXPECT_EQ(same.hi, grid.hi);

    v.set_physical_space(flipped_and_swapped());
    const Box w = world_box(v);
    // Grid box is [0,2] x [0,8] x [0,4]; world x = 10 + gy, world y = -20 - gx, world z = 5 - gz.
    EXPECT_NEAR(w.lo.x, 10.0, 1e-12);
    EXPECT_NEAR(w.hi.x, 18.0, 1e-12);
    EXPECT_NEAR(w.lo.y, -22.0, 1e-12);
    EXPECT_NEAR(w.hi.y, -20.0, 1e-12);
    EXPECT_NEAR(w.lo.z, 1.0, 1e-12);
    EXPECT_NEAR(w.hi.z, 5.0, 1e-12);
}

}  // namespace
}  // namespace vs
