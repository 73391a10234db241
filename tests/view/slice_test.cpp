// Oblique slices: plane geometry, exact trilinear sampling of a linear field, box membership.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/io/phantoms.h"
#include "core/view/slice.h"

namespace vs {
namespace {

// v(i, j, k) = i + 2 j + 3 k: trilinear interpolation reproduces it exactly.
VolumePtr linear_volume(glm::ivec3 n, glm::dvec3 spacing) {
    std::vector<float> values;
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) values.push_back(float(i + 2 * j + 3 * k));
    return std::make_shared<Volume>(n.x, n.y, n.z, spacing, std::move(values), ScalarType::f32, "linear");
}

SlicePlane oblique_plane(const Box& box) {
    SlicePlane p;
    p.centre = box.centre();
    p.normal = glm::normalize(glm::dvec3(1, 2, 3));
    p.u = glm::dvec3(1, 0, 0);
    p.height = 10.0;
    return orthonormalised(p);
}

TEST(Slice, DefaultPlaneFacesTheCameraAndMatchesItsBasis) {
    const VolumePtr v = make_sphere_phantom({17, 17, 17});
    const Box box = data_box(*v);
    CameraSettings cs;
    cs.eye_dir = glm::normalize(glm::dvec3(0.3, -1, 0.2));
    const Camera cam(cs, 64, 64, box);
    const SlicePlane p = default_slice_plane(cam, box);
    EXPECT_NEAR(glm::dot(p.normal, cam.forward()), 1.0, 1e-12);
    // normal = cross(v, u) is the handedness orthonormalised() must keep.
    const SlicePlane q = orthonormalised(p);
    EXPECT_NEAR(glm::length(glm::cross(q.v, q.u) - p.normal), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(q.v - cam.up()), 0.0, 1e-12);
}

TEST(Slice, PointAndProjectAreInverse) {
    const SlicePlane p = oblique_plane({{0, 0, 0}, {10, 10, 10}});
    for (const glm::dvec2 xy : {glm::dvec2(0, 0), glm::dvec2(13.5, 40.25), glm::dvec2(64, 32)}) {
        double depth = 1.0;
        const glm::dvec2 back = slice_project(p, slice_point(p, xy.x, xy.y, 64, 48), 64, 48, &depth);
        EXPECT_NEAR(back.x, xy.x, 1e-9);
        EXPECT_NEAR(back.y, xy.y, 1e-9);
        EXPECT_NEAR(depth, 0.0, 1e-9);
    }
    // The image centre is the plane centre; up on screen is +v.
    EXPECT_NEAR(glm::length(slice_point(p, 32, 24, 64, 48) - p.centre), 0.0, 1e-12);
    EXPECT_GT(glm::dot(slice_point(p, 32, 0, 64, 48) - p.centre, p.v), 0.0);
}

TEST(Slice, SamplesALinearFieldExactlyWithAnisotropicSpacing) {
    const glm::dvec3 spacing(1.0, 0.5, 2.0);
    const VolumePtr v = linear_volume({9, 11, 7}, spacing);
    const SlicePlane p = oblique_plane(data_box(*v));
    const SliceImage img = sample_slice(*v, p, 32, 24);
    const ValueRange r = v->range();
    int inside = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::size_t i = std::size_t(y) * img.width + x;
            if (img.inside[i] == 0.0f) continue;
            ++inside;
            const glm::dvec3 q = slice_point(p, x + 0.5, y + 0.5, 32, 24) / spacing;
            const double expected = (q.x + 2 * q.y + 3 * q.z - r.min) / r.span();
            ASSERT_NEAR(img.value[i], expected, 1e-5) << x << "," << y;
        }
    }
    EXPECT_GT(inside, 100);
}

TEST(Slice, PixelsOutsideTheBoxAreMarked) {
    const VolumePtr v = make_sphere_phantom({9, 9, 9});
    SlicePlane p;
    p.centre = data_box(*v).centre();
    p.height = 33.0;  // four times the box: the border is outside
    const SliceImage img = sample_slice(*v, p, 33, 33);
    EXPECT_EQ(img.inside[0], 0.0f);
    EXPECT_EQ(img.value[0], 0.0f);
    // The middle pixel's centre is the box centre, where the sphere phantom peaks at its maximum.
    EXPECT_EQ(img.inside[16 * 33 + 16], 1.0f);
    EXPECT_NEAR(img.value[16 * 33 + 16], 1.0f, 1e-6f);
}

TEST(Slice, SphereIntersectionRadius) {
    SlicePlane p;
    EXPECT_DOUBLE_EQ(sphere_slice_radius(p, {0, 0, 0}, 5.0), 5.0);
    EXPECT_DOUBLE_EQ(sphere_slice_radius(p, {7, 3, 0}, 5.0), 4.0);  // 3 from the plane y = 0
    EXPECT_DOUBLE_EQ(sphere_slice_radius(p, {0, -6, 0}, 5.0), 0.0);
    EXPECT_TRUE(std::isinf(sphere_slice_radius(p, {0, 100, 0}, kInf)));
}

}  // namespace
}  // namespace vs
