// The explorer's cut-away edits: turning the cut on as one that removes and faces the viewer,
// the slicer's normal for the selected seed only, and the plane a seed cuts with.
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/io/phantoms.h"
#include "core/view/camera.h"
#include "test_support.h"
#include "ui/session/cut_edits.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

Scene two_seeds() {
    Scene s = small_head_scene(8);
    s.matte.seeds = {{{10, 10, 10}, 5.0}, {{20, 20, 20}, 5.0}};
    return s;
}

TEST(CutEdits, TurningOnACutThatStatesNothingMakesItRemoveFacingTheViewer) {
    Scene s = two_seeds();
    EXPECT_TRUE(set_cut_enabled(s, true));
    EXPECT_TRUE(s.cut.enabled);
    EXPECT_EQ(s.cut.floor, 0.0);
    EXPECT_EQ(s.cut.facing, CutFacing::viewer);
    EXPECT_FALSE(set_cut_enabled(s, true));  // already on: nothing changes
    // Off and on again keeps what the user chose: the paper's fade on viewer-facing planes.
    s.cut.floor.reset();
    EXPECT_TRUE(set_cut_enabled(s, false));
    EXPECT_TRUE(set_cut_enabled(s, true));
    EXPECT_FALSE(s.cut.floor.has_value());
    // A scene whose seeds have planes of their own keeps its paper cut along them.
    Scene own = two_seeds();
    own.matte.seeds[0].cut_normal = glm::dvec3(1, 0, 0);
    set_cut_enabled(own, true);
    EXPECT_FALSE(own.cut.floor.has_value());
    EXPECT_EQ(own.cut.facing, CutFacing::normal);
}

TEST(CutEdits, TheSlicersNormalGoesToTheSelectedSeedOnly) {
    Scene s = two_seeds();
    s.cut.enabled = true;
    s.cut.facing = CutFacing::viewer;
    s.camera.eye_dir = {0, -1, 0};  // forward is +y
    SlicePlane plane;
    plane.normal = {0, -1, 0};  // toward the viewer: turned away
    EXPECT_FALSE(give_slicer_normal(s, SeedTool{1, 5.0}, plane)) << "planes facing the viewer take no normal";
    s.cut.facing = CutFacing::normal;
    EXPECT_TRUE(give_slicer_normal(s, SeedTool{1, 5.0}, plane));
    EXPECT_EQ(s.matte.seeds[1].cut_normal, glm::dvec3(0, 1, 0));
    EXPECT_FALSE(s.matte.seeds[0].cut_normal.has_value());
    EXPECT_FALSE(give_slicer_normal(s, SeedTool{1, 5.0}, plane));  // already so
    // No seed selected: the cut's own normal, which seeds without a plane use.
    plane.normal = {0, 0, 1};
    EXPECT_TRUE(give_slicer_normal(s, SeedTool{-1, 5.0}, plane));
    EXPECT_EQ(s.cut.normal, glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.matte.seeds[1].cut_normal, glm::dvec3(0, 1, 0));
}

TEST(CutEdits, ASeedCutsThroughItselfAlongItsNormalOrTheViewingDirection) {
    Scene s = two_seeds();
    const VolumePtr v = make_head_phantom({16, 16, 16});
    s.matte.seeds[0].cut_normal = glm::dvec3(0, 0, 2);
    SlicePlane p = seed_cut_plane(s, *v, s.matte.seeds[0]);
    EXPECT_EQ(p.centre, s.matte.seeds[0].position);
    EXPECT_EQ(p.normal, glm::dvec3(0, 0, 1));
    EXPECT_NEAR(glm::dot(p.u, p.normal), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(p.v, p.normal), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(p.u, p.v) - p.normal), 0.0, 1e-12);
    EXPECT_EQ(seed_cut_plane(s, *v, s.matte.seeds[1]).normal, glm::normalize(s.cut.normal));
    s.cut.facing = CutFacing::viewer;
    const glm::dvec3 forward = world_camera(s.camera, s.image.width, s.image.height, *v).forward();
    EXPECT_NEAR(glm::length(seed_cut_plane(s, *v, s.matte.seeds[0]).normal - forward), 0.0, 1e-12);
}

}  // namespace
}  // namespace vs::testing
