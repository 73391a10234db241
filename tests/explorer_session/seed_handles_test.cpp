// Seed handles on the slice, the plane's outline on the box, and the session files' rules.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "ui/session/plane_box.h"
#include "ui/session/seed_handles.h"
#include "ui/session/session_files.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

// A 100-unit-high plane z = 0 seen on a 200 x 200 image: 2 pixels per unit, centre at (100, 100).
SlicePlane z_plane() {
    SlicePlane p;
    p.centre = {0, 0, 0};
    p.u = {1, 0, 0};
    p.v = {0, 1, 0};
    p.normal = glm::cross(p.v, p.u);
    p.height = 100.0;
    return p;
}

TEST(SeedHandles, MarkersAndCirclesAreFoundUnderTheCursor) {
    const SlicePlane p = z_plane();
    const std::vector<Seed> seeds = {{{0, 0, 0}, 10.0}, {{30, 0, 6}, 10.0}};
    const auto on = seeds_on_slice(p, seeds, 200, 200);
    EXPECT_NEAR(on[0].circle_px, 20.0, 1e-9);
    EXPECT_NEAR(on[1].circle_px, 16.0, 1e-9) << "a sphere 6 units off the plane meets it in a circle of radius 8";
    EXPECT_EQ(hit_seed_handle(on, on[0].centre + glm::dvec2(3, 0), -1).part, HandlePart::marker);
    const HandleHit circle = hit_seed_handle(on, on[0].centre + glm::dvec2(0, 21), -1);
    EXPECT_EQ(circle.seed, 0);
    EXPECT_EQ(circle.part, HandlePart::circle);
    EXPECT_EQ(hit_seed_handle(on, on[0].centre + glm::dvec2(12, 0), -1).part, HandlePart::none);
    EXPECT_EQ(hit_seed_handle(on, on[1].centre, -1).seed, 1);
}

TEST(SeedHandles, DragsMoveTheSeedInThePlaneAndSetTheRadius) {
    const SlicePlane p = z_plane();
    const glm::dvec3 seed{0, 0, 6};
    const glm::dvec3 moved = dragged_seed_position(p, seed, {100, 100}, {120, 100}, 200, 200);
    EXPECT_NEAR(glm::length(moved - (seed + glm::dvec3(10, 0, 0))), 0.0, 1e-9) << "20 px = 10 units, depth kept";
    // A circle through a point 8 units from the centre on the plane: r^2 = 8^2 + 6^2.
    EXPECT_NEAR(radius_through(p, seed, {116, 100}, 200, 200), 10.0, 1e-9);
}

TEST(PlaneBox, AnAxisPlaneThroughTheCentreCutsASquare) {
    const Box box{{-1, -1, -1}, {1, 1, 1}};
    const auto poly = plane_box_polygon(z_plane(), box);
    ASSERT_EQ(poly.size(), 4u);
    for (const auto& q : poly) EXPECT_NEAR(std::abs(q.x) + std::abs(q.y), 2.0, 1e-9);
    SlicePlane outside = z_plane();
    outside.centre = {0, 0, 5};
    EXPECT_TRUE(plane_box_polygon(outside, box).empty());
}

TEST(PlaneBox, AnObliquePlaneThroughTheCentreCutsAHexagon) {
    SlicePlane p = z_plane();
    p.normal = glm::normalize(glm::dvec3(1, 1, 1));
    p.u = glm::normalize(glm::dvec3(1, -1, 0));
    p.v = glm::cross(p.normal, p.u);
    const auto poly = plane_box_polygon(p, Box{{-1, -1, -1}, {1, 1, 1}});
    ASSERT_EQ(poly.size(), 6u);
    for (const auto& q : poly) EXPECT_NEAR(glm::dot(q, p.normal), 0.0, 1e-9);
    // In order around the centre: consecutive points are neighbours (equal sides of sqrt 2).
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(glm::length(poly[i] - poly[(i + 1) % 6]), std::sqrt(2.0), 1e-9);
}

TEST(SessionFiles, ShippedExamplesAndReadOnlyFilesAreNotTheUsersOwn) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vseeds_session_files_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "assets");
    std::ofstream(dir / "assets" / "head.vseeds.json") << "{}";
    std::ofstream(dir / "mine.vseeds.json") << "{}";
    std::ofstream(dir / "locked.vseeds.json") << "{}";
    std::filesystem::permissions(dir / "locked.vseeds.json", std::filesystem::perms::owner_read);
    EXPECT_FALSE(is_users_own_session((dir / "assets" / "head.vseeds.json").string()));
    EXPECT_TRUE(is_users_own_session((dir / "mine.vseeds.json").string()));
    EXPECT_TRUE(is_users_own_session((dir / "new.vseeds.json").string())) << "a new file is the user's";
    if (::geteuid() != 0) {
        EXPECT_FALSE(is_users_own_session((dir / "locked.vseeds.json").string()));
    }
    // Save As proposes the name in the working folder, never the shipped file itself.
    EXPECT_EQ(save_as_proposal((dir / "assets" / "head.vseeds.json").string(), dir.string()),
              (dir / "head.vseeds.json").string());
    EXPECT_EQ(save_as_proposal((dir / "mine.vseeds.json").string(), dir.string()), (dir / "mine-mine.vseeds.json").string());
    std::filesystem::remove_all(dir);
}

TEST(SessionFiles, ExportsAreAbsoluteInTheSessionsFolder) {
    EXPECT_EQ(export_path_for("", "/data/s/head.vseeds.json", "/work"), "/data/s/head.png");
    EXPECT_EQ(export_path_for("out/a.png", "/data/s/head.vseeds.json", "/work"), "/data/s/out/a.png");
    EXPECT_EQ(export_path_for("/tmp/b.exr", "/data/s/head.vseeds.json", "/work"), "/tmp/b.exr");
    EXPECT_EQ(export_path_for("", "", "/work"), "/work/vseeds.png");
}

TEST(SessionFiles, TheSessionViewRoundTrips) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vseeds_session_view_test";
    std::filesystem::create_directories(dir);
    const std::string scene = (dir / "s.vseeds.json").string();
    EXPECT_EQ(session_view_path(scene), (dir / "s.vseeds.explorer.json").string());
    SlicePlane p = z_plane();
    p.centre = {1, 2, 3};
    save_session_view(scene, {p, 2, {2, 3, 7}});
    const auto back = load_session_view(scene);
    ASSERT_TRUE(back && back->plane);
    EXPECT_EQ(back->selected, 2);
    EXPECT_EQ(back->seed_numbers, (std::vector<int>{2, 3, 7}));
    EXPECT_NEAR(glm::length(back->plane->centre - p.centre), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(back->plane->normal - p.normal), 0.0, 1e-12);
    EXPECT_EQ(back->server, "") << "a session saved from a local volume names no server";
    save_session_view(scene, {std::nullopt, 0, {1}, "cluster:7070"});
    ASSERT_TRUE(load_session_view(scene));
    EXPECT_EQ(load_session_view(scene)->server, "cluster:7070");
    std::ofstream(session_view_path(scene)) << "{ broken";
    EXPECT_FALSE(load_session_view(scene)) << "a damaged file is ignored";
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vs::testing
