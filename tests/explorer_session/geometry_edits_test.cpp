// Geometry corrections from the information pane: a flip names the other end of one axis, and a
// reload with corrected geometry keeps every seed on its voxels and shows the default view.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/scene_file/scene_volume.h"
#include "core/view/standard_views.h"
#include "ui/session/geometry_edits.h"

namespace vs::ui {
namespace {

LoadedScene sphere_scene() {
    Scene s;
    s.volume.phantom = "sphere";
    s.volume.size = glm::ivec3(10, 12, 14);
    VolumePtr volume = load_scene_volume(s);
    return {std::move(s), std::move(volume)};
}

TEST(GeometryEdits, EachFlipTurnsOneAnatomicalPair) {
    const auto [s, volume, labels] = sphere_scene();
    EXPECT_EQ(with_flipped_axis(s.volume, *volume, 0).orientation, "RPS");
    EXPECT_EQ(with_flipped_axis(s.volume, *volume, 1).orientation, "LAS");
    EXPECT_EQ(with_flipped_axis(s.volume, *volume, 2).orientation, "LPI");
}

TEST(GeometryEdits, AReloadWithAnotherOrientationKeepsSeedsOnTheirVoxels) {
    auto [s, volume, labels] = sphere_scene();
    const glm::dvec3 voxel(2, 3, 11);  // a grid index
    s.matte.seeds.push_back({voxel * volume->spacing(), 4.0});
    s.cut.normal = glm::dvec3(0, 0, 1);
    s.camera.eye_dir = glm::normalize(glm::dvec3(1, 1, 1));

    Scene reloaded = s;
    reloaded.volume = with_flipped_axis(s.volume, *volume, 2);
    reloaded.volume.spacing = glm::dvec3(1, 1, 2);
    const VolumePtr reloaded_volume = load_scene_volume(reloaded);
    ASSERT_TRUE(carry_scene_to_geometry(s, *volume, *reloaded_volume));
    const Volume& v = *reloaded_volume;
    const glm::dvec3 back = v.physical_space().grid_from_world(s.matte.seeds[0].position) / v.spacing();
    EXPECT_NEAR(glm::length(back - voxel), 0.0, 1e-12);
    EXPECT_EQ(s.cut.normal, glm::dvec3(0, 0, -1));  // the same grid direction, now pointing inferior
    const CameraSettings front = default_view(v, 1.0, s.camera);
    EXPECT_EQ(s.camera.eye_dir, front.eye_dir);
    EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
    // The same geometry again changes nothing.
    EXPECT_FALSE(carry_scene_to_geometry(s, v, *reloaded_volume));
}

}  // namespace
}  // namespace vs::ui
