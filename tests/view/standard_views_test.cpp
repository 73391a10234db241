// Standard views and slicer planes: directions against the LPS convention, the box fit, the
// labels, and a synthetic asymmetric head that must open upright, seen from the front.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/view/standard_views.h"
#include "test_support.h"

namespace vs {
namespace {

constexpr bool kAnatomical = true;

// A 40^3 LPS volume (identity directions: i to the left, j to posterior, k to superior), dim
// everywhere but for one bright blob at the patient's superior-anterior-left.
VolumePtr asymmetric_head() {
    const int n = 40;
    std::vector<float> v(std::size_t(n) * n * n, 0.0f);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const glm::dvec3 d = glm::dvec3(i, j, k) - glm::dvec3(30, 8, 32);  // +x left, -y anterior, +z superior
                if (glm::length(d) < 5.0) v[(std::size_t(k) * n + j) * n + i] = 1.0f;
            }
    auto vol = std::make_shared<Volume>(n, n, n, glm::dvec3(1.0), std::move(v), ScalarType::u8, "asymmetric head");
    PhysicalSpace space;
    space.anatomical = kAnatomical;
    vol->set_physical_space(space);
    return vol;
}

// The centroid (x, y) of pixels brighter than half.
glm::dvec2 bright_centroid(const Image& im) {
    glm::dvec2 sum(0.0);
    int count = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            if (im.at(x, y).x > 0.5) {
                sum += glm::dvec2(x + 0.5, y + 0.5);
                ++count;
            }
    EXPECT_GT(count, 0);
    return count ? sum / double(count) : glm::dvec2(-1.0);
}

Scene head_scene(const Volume& head, StandardView v, bool use_default) {
    Scene s = testing::ambient_scene(64, 64);
    s.opacity_map = {OpacityPoints{{0, 0}, {0.4, 0}, {0.6, 1}, {1, 1}}, OpacityInterpolation::linear};
    s.camera = use_default ? default_view(head, 1.0) : standard_view(v, world_box(head), 1.0);
    return s;
}

TEST(StandardViews, TheAsymmetricHeadOpensUprightFromTheFront) {
    const VolumePtr head = asymmetric_head();
    const glm::dvec2 c = bright_centroid(render_once(head_scene(*head, StandardView::anterior, true), head).image);
    EXPECT_LT(c.y, 32.0 - 8.0) << "superior must be at the top";
    EXPECT_GT(c.x, 32.0 + 8.0) << "seen from the front, the patient's left is on the screen's right";
}

TEST(StandardViews, EachViewPutsTheBlobWhereTheConventionSays) {
    // Blob at left (+x), anterior (-y), superior (+z). Screen: x right, y down.
    struct Case {
        StandardView view;
        int right, down;  // expected sign of the centroid's offset from the centre
    };
    const Case cases[] = {
        {StandardView::anterior, +1, -1},  // left on the right, superior up
        {StandardView::posterior, -1, -1}, // left on the left
        {StandardView::left, -1, -1},      // from the left: anterior on the screen's left
        {StandardView::right, +1, -1},     // from the right: anterior on the right
        {StandardView::superior, -1, -1},  // from above, anterior up: the patient's left on the screen's left
        {StandardView::inferior, +1, -1},  // from below, anterior up: left on the right
    };
    const VolumePtr head = asymmetric_head();
    for (const Case& c : cases) {
        const glm::dvec2 p = bright_centroid(render_once(head_scene(*head, c.view, false), head).image) - glm::dvec2(32.0);
        EXPECT_EQ(p.x > 4.0 ? 1 : p.x < -4.0 ? -1 : 0, c.right) << standard_view_name(c.view);
        EXPECT_EQ(p.y > 4.0 ? 1 : p.y < -4.0 ? -1 : 0, c.down) << standard_view_name(c.view);
    }
}

TEST(StandardViews, TheHeightFitsTheBoxAcrossTheView) {
    const Box box{{0, 0, 0}, {100, 40, 20}};
    // Anterior: screen right is x (100 wide), up is z (20 tall); aspect 2 makes the width decide.
    const CameraSettings c = standard_view(StandardView::anterior, box, 2.0);
    ASSERT_TRUE(c.height && c.target);
    EXPECT_NEAR(*c.height, 50.0 * 1.08, 1e-9);
    EXPECT_EQ(*c.target, box.centre());
    const CameraSettings s = standard_view(StandardView::superior, box, 1.0);
    EXPECT_NEAR(*s.height, 100.0 * 1.08, 1e-9);  // up is y (40), right is x (100)
}

TEST(StandardViews, ProjectionIsKept) {
    CameraSettings persp;
    persp.projection = Projection::perspective;
    EXPECT_EQ(standard_view(StandardView::left, Box{{0, 0, 0}, {1, 1, 1}}, 1.0, persp).projection,
              Projection::perspective);
}

TEST(SliceOrientations, PlanesAreOrthonormalAndLabelledAsRadiologistsRead) {
    const Box box{{0, 0, 0}, {10, 20, 30}};
    struct Case {
        SliceOrientation o;
        const char *right, *up, *normal;
    };
    const Case cases[] = {{SliceOrientation::axial, "L", "A", "S"},
                          {SliceOrientation::coronal, "L", "S", "P"},
                          {SliceOrientation::sagittal, "P", "S", "R"}};
    for (const Case& c : cases) {
        const SlicePlane p = standard_slice_plane(c.o, box);
        EXPECT_EQ(p.centre, box.centre());
        EXPECT_NEAR(glm::dot(p.u, p.v), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(p.normal - glm::cross(p.v, p.u)), 0.0, 1e-12);
        EXPECT_EQ(direction_label(p.u, true), c.right) << slice_orientation_name(c.o);
        EXPECT_EQ(direction_label(p.v, true), c.up) << slice_orientation_name(c.o);
        EXPECT_EQ(direction_label(p.normal, true), c.normal) << slice_orientation_name(c.o);
        EXPECT_EQ(direction_label(-p.u, true), c.o == SliceOrientation::sagittal ? "A" : "R");
    }
}

TEST(DirectionLabels, NearestAxisAndGridNamesWithoutAnatomy) {
    EXPECT_EQ(direction_label({0.2, -0.9, 0.3}, true), "A");
    EXPECT_EQ(direction_label({0.2, -0.9, 0.3}, false), "-y");
    EXPECT_EQ(direction_label({0.0, 0.0, -1.0}, true), "I");
    // The volume's orientation code names each grid axis by the label of the way it runs.
    const auto code = [](glm::dmat3 d) {
        PhysicalSpace s;
        s.directions = d;
        return orientation_code(s);
    };
    EXPECT_EQ(code(glm::dmat3(1.0)), "LPS");
    EXPECT_EQ(code(glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1))), "RAS");
    // An axis swap: i runs superior, j left, k anterior.
    const glm::dmat3 swap(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0));
    EXPECT_EQ(code(swap), "SLA");
    for (int c = 0; c < 3; ++c) EXPECT_EQ(std::string(1, code(swap)[std::size_t(c)]), direction_label(swap[c], true));
}

}  // namespace
}  // namespace vs
