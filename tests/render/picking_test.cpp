// Picking: the first point where the composited opacity passes the threshold, honouring the matte.
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/view/camera.h"
#include "core/io/phantoms.h"
#include "core/render/picking.h"
#include "test_support.h"

namespace vs {
namespace {

// The sphere phantom with opacity 1 where v >= 0.5, i.e. a solid ball of radius R/2.
const VolumePtr& ball_volume() {
    static const VolumePtr ball = make_sphere_phantom({33, 33, 33});
    return ball;
}

Scene ball_scene() {
    Scene s = testing::ambient_scene(32, 32);
    s.opacity_map = {OpacityPoints{{0.49, 0.0}, {0.5, 1.0}}, OpacityInterpolation::linear};
    return s;
}

TEST(Picking, FindsTheFrontOfAnOpaqueBall) {
    const Scene s = ball_scene();
    const Box box = data_box(*ball_volume());
    const Camera cam(s.camera, 32, 32, box);
    const double ball = 0.5 * sphere_phantom_radius({33, 33, 33});
    const auto hit = pick_surface(s, ball_volume(), 16.0, 16.0);
    ASSERT_TRUE(hit.has_value());
    // On the central ray the ball's front is at distance R/2 from the centre, toward the viewer.
    const glm::dvec3 d = *hit - box.centre();
    EXPECT_NEAR(glm::dot(d, cam.eye_dir()), ball, 0.75);
    EXPECT_NEAR(glm::length(d - cam.eye_dir() * glm::dot(d, cam.eye_dir())), 0.0, 0.75);
}

TEST(Picking, MissesWhereTheRayMeetsNothingOpaque) {
    const Scene s = ball_scene();
    EXPECT_FALSE(pick_surface(s, ball_volume(), 0.5, 0.5).has_value());  // the corner ray passes beside the ball
}

TEST(Picking, HonoursTheMatte) {
    Scene s = ball_scene();
    s.matte.enabled = true;
    s.matte.mn = 0.0;  // outside every seed nothing is visible
    s.matte.seeds = {{{1, 1, 1}, 2.0}};
    EXPECT_FALSE(pick_surface(s, ball_volume(), 16.0, 16.0).has_value());
    s.matte.seeds = {{data_box(*ball_volume()).centre(), 100.0}};
    EXPECT_TRUE(pick_surface(s, ball_volume(), 16.0, 16.0).has_value());
}

TEST(Picking, TheDisplayedSurfaceIsFoundWhereTheMatteDimsIt) {
    Scene s = ball_scene();
    s.matte.enabled = true;
    s.matte.mn = 0.01;  // far from the seed the ball is faint but still displayed
    s.matte.seeds = {{{1, 1, 1}, 2.0}};
    const Box box = data_box(*ball_volume());
    const Camera cam(s.camera, 32, 32, box);
    EXPECT_FALSE(pick_surface(s, ball_volume(), 16.0, 16.0).has_value()) << "a fixed opacity threshold is never reached";
    const auto hit = pick_displayed_surface(s, ball_volume(), 16.0, 16.0);
    ASSERT_TRUE(hit.has_value());
    // Half the pixel's opacity is gathered inside the ball's front half on the central ray.
    const double ball = 0.5 * sphere_phantom_radius({33, 33, 33});
    const double along = glm::dot(*hit - box.centre(), cam.eye_dir());
    EXPECT_GT(along, -0.75);
    EXPECT_LT(along, ball + 0.75);
    EXPECT_FALSE(pick_displayed_surface(s, ball_volume(), 0.5, 0.5).has_value()) << "the corner ray shows nothing";
}

TEST(Picking, TheDisplayedSurfaceOfAnOpaqueBallIsItsFront) {
    const Scene s = ball_scene();
    const Box box = data_box(*ball_volume());
    const Camera cam(s.camera, 32, 32, box);
    const auto a = pick_surface(s, ball_volume(), 16.0, 16.0), b = pick_displayed_surface(s, ball_volume(), 16.0, 16.0);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(glm::dot(*b - box.centre(), cam.eye_dir()), glm::dot(*a - box.centre(), cam.eye_dir()), 0.75);
}

}  // namespace
}  // namespace vs
