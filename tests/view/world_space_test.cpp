// World space in the view layer: a camera carried into grid space makes the same rays, the
// default camera frames the world box, and a world slice plane samples the oriented grid.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/view/camera.h"
#include "core/view/slice.h"

namespace vs {
namespace {

// A 5x4x3 volume whose value is its voxel index x, placed by a rotation and a flip.
VolumePtr placed_volume(PhysicalSpace& space) {
    std::vector<float> values;
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) values.push_back(float(i + 10 * j + 100 * k));
    auto v = std::make_shared<Volume>(5, 4, 3, glm::dvec3(1.0, 2.0, 0.5), values, ScalarType::f32, "placed");
    space.directions = glm::dmat3(0, 0, -1, 1, 0, 0, 0, -1, 0);  // i -> -z, j -> +x, k -> -y
    space.origin = {10, 20, 30};
    space.anatomical = true;
    v->set_physical_space(space);
    return v;
}

TEST(WorldSpace, GridCameraMakesTheSameRaysInGridCoordinates) {
    PhysicalSpace space;
    const VolumePtr v = placed_volume(space);
    CameraSettings settings;
    settings.projection = Projection::perspective;
    settings.eye_dir = glm::normalize(glm::dvec3(0.3, -1, 0.4));
    const Camera world = world_camera(settings, 20, 10, *v);
    const Camera grid = world.in_grid_space(space);
    for (const glm::dvec2 px : {glm::dvec2(0, 0), glm::dvec2(19, 9), glm::dvec2(7.5, 3.25)}) {
        const Ray w = world.pixel_ray(px.x, px.y), g = grid.pixel_ray(px.x, px.y);
        for (const double t : {0.0, 3.0, 40.0}) {
            const glm::dvec3 back = space.world_from_grid(g.origin + t * g.dir);
            EXPECT_NEAR(glm::length(back - (w.origin + t * w.dir)), 0.0, 1e-9);
        }
    }
    // The default target is the world box centre, which is where the grid box centre lands.
    EXPECT_NEAR(glm::length(space.world_from_grid(data_box(*v).centre()) - world_box(*v).centre()), 0.0, 1e-12);
}

TEST(WorldSpace, IdentityCameraIsUnchanged) {
    std::vector<float> values(8, 1.0f);
    const Volume v(2, 2, 2, glm::dvec3(1.0), values, ScalarType::f32, "plain");
    const Camera c = world_camera(CameraSettings{}, 8, 8, v);
    const Camera g = c.in_grid_space(v.physical_space());
    EXPECT_EQ(g.eye(), c.eye());
    EXPECT_EQ(g.forward(), c.forward());
    EXPECT_EQ(g.pixel_ray(3, 4).origin, c.pixel_ray(3, 4).origin);
}

TEST(WorldSpace, SlicePlaneIsInWorldSpace) {
    PhysicalSpace space;
    const VolumePtr v = placed_volume(space);
    // The plane through voxel (2, 1, 1)'s centre, facing along the world direction of k (-y).
    const glm::dvec3 centre = space.world_from_grid(glm::dvec3(2, 1, 1) * v->spacing());
    SlicePlane plane;
    plane.centre = centre;
    plane.normal = {0, -1, 0};
    plane.u = {1, 0, 0};  // world +x: grid j
    plane.v = glm::cross(plane.u, plane.normal);
    plane.height = 1.0;
    const SliceImage img = sample_slice(*v, plane, 1, 1);
    ASSERT_EQ(img.inside[0], 1.0f);
    const float expected = float((2 + 10 * 1 + 100 * 1 - v->range().min) / v->range().span());
    EXPECT_NEAR(img.value[0], expected, 1e-6);
    EXPECT_TRUE(inside_volume(*v, centre));
    EXPECT_FALSE(inside_volume(*v, glm::dvec3(0.0)));  // inside the grid box, but not in world space
}

}  // namespace
}  // namespace vs
