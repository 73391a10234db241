// Geometry corrections from the information pane: a flip names the other end of one axis, and a
// reload with corrected geometry keeps every seed on its voxels and shows the default view.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/scene_file/scene_volume.h"
#include "core/view/standard_views.h"
#include "ui/session/geometry_edits.h"

namespace vs::ui {
namespace {

Scene sphere_scene() {
    Scene s;
    s.volume.phantom = "sphere";
    s.volume.size = glm::ivec3(10, 12, 14);
    load_scene_volume(s);
    return s;
}

TEST(GeometryEdits, EachFlipTurnsOneAnatomicalPair) {
    const Scene s = sphere_scene();
    EXPECT_EQ(with_flipped_axis(s.volume, *s.volume.data, 0).orientation, "RPS");
    EXPECT_EQ(with_flipped_axis(s.volume, *s.volume.data, 1).orientation, "LAS");
    EXPECT_EQ(with_flipped_axis(s.volume, *s.volume.data, 2).orientation, "LPI");
    EXPECT_FALSE(with_flipped_axis(s.volume, *s.volume.data, 2).data);
}

TEST(GeometryEdits, AReloadWithAnotherOrientationKeepsSeedsOnTheirVoxels) {
    Scene s = sphere_scene();
    const glm::dvec3 voxel(2, 3, 11);  // a grid index
    s.matte.seeds.push_back({voxel * s.volume.data->spacing(), 4.0});
    s.cut.normal = glm::dvec3(0, 0, 1);
    s.camera.eye_dir = glm::normalize(glm::dvec3(1, 1, 1));

    Scene reloaded = s;
    reloaded.volume = with_flipped_axis(s.volume, *s.volume.data, 2);
    reloaded.volume.spacing = glm::dvec3(1, 1, 2);
    load_scene_volume(reloaded);
    ASSERT_TRUE(carry_scene_to_geometry(s, reloaded.volume.data));
    const Volume& v = *s.volume.data;
    const glm::dvec3 back = v.physical_space().grid_from_world(s.matte.seeds[0].position) / v.spacing();
    EXPECT_NEAR(glm::length(back - voxel), 0.0, 1e-12);
    EXPECT_EQ(s.cut.normal, glm::dvec3(0, 0, -1));  // the same grid direction, now pointing inferior
    const CameraSettings front = default_view(v, 1.0, s.camera);
    EXPECT_EQ(s.camera.eye_dir, front.eye_dir);
    EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
    // The same geometry again changes nothing.
    EXPECT_FALSE(carry_scene_to_geometry(s, reloaded.volume.data));
}

}  // namespace
}  // namespace vs::ui
