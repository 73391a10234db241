// Geometry: the sphere's silhouette against the analytic disc, and perspective -> orthographic.
#include <gtest/gtest.h>

#include "core/view/camera.h"
#include "test_support.h"

namespace vs {
namespace {

// Opaque wherever v > 0, i.e. inside the sphere.
const VolumePtr& sphere() {
    static const VolumePtr sphere = make_sphere_phantom({65, 65, 65});
    return sphere;
}

// A scene for sphere().
Scene sphere_scene(int pixels) {
    Scene s = testing::ambient_scene(pixels, pixels);
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.3, -1.0, 0.5));
    s.camera.up = {0, 0, 1};
    s.camera.height = 64.0;
    s.opacity_map = {OpacityPoints{{-2, 0}, {-0.002, 0}, {0.0, 1}, {2, 1}}, OpacityInterpolation::linear};
    s.sampling.step = 0.25;
    return s;
}

TEST(Silhouette, SphereMatchesAnalyticDisc) {
    const int px = 128;
    const Scene s = sphere_scene(px);
    const Image im = render_once(s, sphere()).image;
    const double radius_px = sphere_phantom_radius({65, 65, 65}) / (64.0 / px);
    int mismatched = 0, checked = 0;
    for (int y = 0; y < px; ++y) {
        for (int x = 0; x < px; ++x) {
            const double d = std::hypot(x + 0.5 - px / 2.0, y + 0.5 - px / 2.0);
            if (std::abs(d - radius_px) < 1.0) continue;  // the one-pixel rim is partial coverage
            ++checked;
            const bool inside = d < radius_px;
            if ((im.at(x, y).x > 0.5) != inside) ++mismatched;
        }
    }
    EXPECT_GT(checked, px * px * 9 / 10);
    EXPECT_EQ(mismatched, 0);
}

TEST(Camera, PixelCentresFollowTheDesignConvention) {
    CameraSettings c;
    c.target = glm::dvec3(10, 20, 30);
    c.eye_dir = {0, -1, 0};
    c.up = {0, 0, 1};
    c.height = 8.0;
    const Camera cam(c, 4, 4, Box{glm::dvec3(0), glm::dvec3(40)});
    // Pixel (0,0) is the top-left: offset -1.5 px right and +1.5 px up, at 2 world units a pixel.
    const Ray r = cam.pixel_ray(0, 0);
    EXPECT_NEAR(r.origin.x, 10 - 3.0, 1e-12);
    EXPECT_NEAR(r.origin.z, 30 + 3.0, 1e-12);
    EXPECT_NEAR(r.dir.y, 1.0, 1e-12);
    double x, y;
    ASSERT_TRUE(cam.project(r.origin + r.dir * 5.0, x, y));
    EXPECT_NEAR(x, 0.0, 1e-9);
    EXPECT_NEAR(y, 0.0, 1e-9);
}

TEST(Camera, NarrowPerspectiveConvergesToOrthographic) {
    Scene ortho = sphere_scene(64);
    ortho.opacity_map = {OpacityPoints{{-2, 0}, {0.0, 0.0}, {1.0, 0.3}, {2, 0.3}}, OpacityInterpolation::linear};
    const Image a = render_once(ortho, sphere()).image;
    double previous = 1e9;
    for (double fov : {8.0, 2.0, 0.25}) {
        Scene persp = ortho;
        persp.camera.projection = Projection::perspective;
        persp.camera.fov_y_deg = fov;
        persp.camera.distance = *ortho.camera.height / (2.0 * std::tan(fov * M_PI / 360.0));
        const ImageError e = compare_images(a, render_once(persp, sphere()).image);
        EXPECT_LT(e.rmse, previous);
        previous = e.rmse;
    }
    EXPECT_LT(previous, 2e-3);
}

TEST(Camera, InsideTheVolumePerspectiveStartsAtTheEye) {
    const VolumePtr cube = make_uniform_phantom({16, 16, 16}, 1.0f);
    Scene s = testing::ambient_scene(8, 8);
    s.camera.projection = Projection::perspective;
    s.camera.target = glm::dvec3(7.5, 7.5, 7.5);
    s.camera.eye_dir = {0, -1, 0};
    s.camera.distance = 2.0;  // eye at y = 5.5, inside
    s.camera.fov_y_deg = 1.0;
    s.opacity_map = testing::constant_opacity(0.1);
    const Image im = render_once(s, cube).image;
    // From y = 5.5 to the far face at y = 15: 9.5 voxel steps (to within the narrow cone).
    EXPECT_NEAR(im.at(4, 4).x, 1 - std::pow(0.9, 9.5), 2e-3);
}

}  // namespace
}  // namespace vs
