// Navigation maths: arcball, orbit direction, zoom, and pans that keep content under the mouse.
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/view/navigation.h"

namespace vs {
namespace {

constexpr int kW = 200, kH = 100;

CameraSettings resolved(Projection projection) {
    CameraSettings c;
    c.projection = projection;
    c.eye_dir = glm::normalize(glm::dvec3(0.2, -1.0, 0.3));
    return resolve_camera(c, Box{{0, 0, 0}, {50, 40, 30}});
}

TEST(Navigation, ArcballMapsTheCentreToThePoleAndTheRimOutside) {
    const glm::dvec3 pole = arcball_point({kW / 2.0, kH / 2.0}, kW, kH);
    EXPECT_NEAR(glm::length(pole - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
    const glm::dvec3 rim = arcball_point({kW, kH / 2.0}, kW, kH);  // beyond the ball: on its rim
    EXPECT_NEAR(glm::length(rim - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
    const glm::dquat none = arcball_rotation({30, 40}, {30, 40}, kW, kH);
    EXPECT_NEAR(none.w, 1.0, 1e-12);
}

TEST(Navigation, DraggingRightTurnsTheVolumeRight) {
    const CameraSettings c = resolved(Projection::orthographic);
    const Camera before(c, kW, kH, Box{{0, 0, 0}, {50, 40, 30}});
    const CameraSettings o = orbit_camera(c, {100, 50}, {120, 50}, kW, kH);
    // The camera swings left about the target, so the volume's front turns to the right.
    EXPECT_LT(glm::dot(o.eye_dir - c.eye_dir, before.right()), -0.05);
    EXPECT_NEAR(glm::dot(o.eye_dir - c.eye_dir, before.up()), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(o.eye_dir), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(o.eye_dir, o.up), 0.0, 1e-12);
    EXPECT_EQ(*o.target, *c.target);
}

TEST(Navigation, ZoomScalesHeightOrDistance) {
    const CameraSettings o = zoom_camera(resolved(Projection::orthographic), 2.0);
    EXPECT_NEAR(*o.height, 0.5 * *resolved(Projection::orthographic).height, 1e-12);
    const CameraSettings p = zoom_camera(resolved(Projection::perspective), 0.5);
    EXPECT_NEAR(*p.distance, 2.0 * *resolved(Projection::perspective).distance, 1e-12);
}

TEST(Navigation, PanKeepsThePointUnderTheMouse) {
    const Box box{{0, 0, 0}, {50, 40, 30}};
    for (const Projection proj : {Projection::orthographic, Projection::perspective}) {
        const CameraSettings c = resolved(proj);
        const Camera before(c, kW, kH, box);
        const glm::dvec3 p = *c.target;  // the target lies under the image centre
        const CameraSettings moved = pan_camera(c, {12, -7}, kH);
        double x, y;
        ASSERT_TRUE(Camera(moved, kW, kH, box).project(p, x, y));
        double x0, y0;
        ASSERT_TRUE(before.project(p, x0, y0));
        EXPECT_NEAR(x - x0, 12.0, 1e-6);
        EXPECT_NEAR(y - y0, -7.0, 1e-6);
    }
}

TEST(Navigation, SliceMovesKeepTheirPromises) {
    SlicePlane s;
    s.centre = {10, 10, 10};
    s.height = 40;
    const SlicePlane r = rotate_slice(s, {100, 50}, {130, 60}, kW, kH);
    EXPECT_NEAR(glm::length(r.normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(r.normal, r.u), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(r.v, r.u) - r.normal), 0.0, 1e-12);
    EXPECT_GT(glm::length(r.normal - s.normal), 0.05);
    EXPECT_EQ(r.centre, s.centre);

    const glm::dvec3 p = slice_point(s, 70, 20, kW, kH);
    const glm::dvec2 q = slice_project(pan_slice(s, {5, 9}, kH), p, kW, kH);
    EXPECT_NEAR(q.x, 75.0, 1e-9);
    EXPECT_NEAR(q.y, 29.0, 1e-9);

    EXPECT_NEAR(glm::length(push_slice(s, 3.0).centre - (s.centre + 3.0 * s.normal)), 0.0, 1e-12);
}

}  // namespace
}  // namespace vs
