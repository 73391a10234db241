// Physical space from every format: one asymmetric object stored identity / flipped / axis-cycled /
// mirrored renders the same from one world camera, and the readers agree with the format libraries.
#include <gtest/gtest.h>
#include <nifti2_io.h>
#include <teem/nrrd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include <glm/geometric.hpp>

#include "core/io/load_volume.h"
#include "core/io/phantoms.h"
#include "core/render/picking.h"
#include "core/view/camera.h"
#include "core/view/slice.h"
#include "io_test_helpers.h"
#include "oriented_fixture_helpers.h"
#include "test_support.h"

namespace vs {
namespace {

const glm::ivec3 kWorldDims{18, 17, 13};
const glm::dvec3 kWorldSpacing{1.0, 1.2, 0.9};

// A shaded, depth-cued scene with a seed and a cut, all placed in world space.
Scene world_scene(Projection projection) {
    Scene s;
    s.image.width = 40;
    s.image.height = 36;
    s.camera.projection = projection;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.5, -1.0, 0.35));
    s.camera.up = {0, 0, 1};
    s.colour_map.explicit_keys() = {{0, {0.2, 0.1, 0.05}}, {800, {0.9, 0.6, 0.4}}, {2000, {1, 1, 0.9}}};
    s.opacity_map = {OpacityPoints{{0, 0}, {300, 0}, {1500, 0.7}, {2000, 0.9}}, OpacityInterpolation::linear};
    s.matte.enabled = true;
    s.matte.mn = 0.3;
    s.matte.seeds = {{{12.0, 8.0, 7.0}, 6.0}};
    s.cut.enabled = true;
    s.cut.normal = glm::normalize(glm::dvec3(-0.4, 1.0, -0.2));
    s.render.progressive = false;
    return s;
}

double max_difference(const Image& a, const Image& b) {
    double worst = 0.0;
    for (std::size_t n = 0; n < a.pixels.size(); ++n)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(a.pixels[n][c] - b.pixels[n][c])));
    return worst;
}

double max_value(const Image& a) {
    double top = 0.0;
    for (const auto& p : a.pixels) top = std::max({top, double(p.x), double(p.y), double(p.z)});
    return top;
}

glm::ivec2 brightest_pixel(const Image& a) {
    std::size_t best = 0;
    for (std::size_t n = 0; n < a.pixels.size(); ++n)
        if (a.pixels[n].x + a.pixels[n].y + a.pixels[n].z > a.pixels[best].x + a.pixels[best].y + a.pixels[best].z)
            best = n;
    return {int(best % std::size_t(a.width)), int(best / std::size_t(a.width))};
}

// The scene rendered with float shading from the gradient, uncached: the normal's 16-bit code
// is taken in grid space, so storages that turn the grid round the object quantise the same
// normal to different codes (up to 1e-3 apart in the image, core/README.md, Shading); float
// shading leaves only the rays' float rounding to compare.
Image render_float_shaded(const Scene& scene, const VolumePtr& volume) {
    RenderCaches caches;
    CancelToken never;
    RenderPolicy policy;
    policy.table_shading = false;
    return render(scene, volume, caches, never, {}, policy).image;
}

// The same voxels with the identity physical space: what a reader that ignored orientation gives.
VolumePtr without_orientation(const Volume& v) {
    return std::make_shared<const Volume>(v.nx(), v.ny(), v.nz(), v.spacing(), v.voxels(), v.source_type(), v.name());
}

void expect_space_near(const PhysicalSpace& got, const PhysicalSpace& want, const std::string& what) {
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(got.origin[a], want.origin[a], 1e-4) << what << " origin " << a;
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(got.directions[a][r], want.directions[a][r], 1e-6) << what << " direction " << a << "," << r;
    }
    EXPECT_TRUE(got.anatomical) << what;
}

// Writes each storage with `write`, loads it, checks its geometry and renders it: every image
// must match the identity's, and the flipped one read without its geometry must not.
void expect_same_renders(const std::function<std::string(const test::TempDir&, const test::StoredGrid&, int)>& write,
                         bool right_handed_only) {
    test::TempDir dir;
    for (const Projection projection : {Projection::orthographic, Projection::perspective}) {
        std::optional<Image> reference, table_reference;
        std::optional<glm::dvec3> reference_pick;
        glm::ivec2 pick_at{0};
        for (std::size_t n = 0; n < test::storages().size(); ++n) {
            const test::Storage& storage = test::storages()[n];
            if (right_handed_only && std::string(storage.name) == "mirrored") continue;
            const test::StoredGrid grid = test::store_object(storage, kWorldDims, kWorldSpacing);
            const VolumePtr volume = load_volume(write(dir, grid, int(n) + 10 * int(projection)));
            ASSERT_EQ(volume->dims(), grid.dims) << storage.name;
            for (int a = 0; a < 3; ++a) EXPECT_NEAR(volume->spacing()[a], grid.spacing[a], 1e-5) << storage.name;
            expect_space_near(volume->physical_space(), grid.space, storage.name);
            const Scene scene = world_scene(projection);
            const Image image = render_float_shaded(scene, volume);
            const Image table_image = render_once(scene, volume).image;
            if (!reference) pick_at = brightest_pixel(image);
            Scene unmatted = scene;  // the matte's mn would keep the opacity below the threshold
            unmatted.matte.enabled = false;
            const auto pick = pick_surface(unmatted, volume, pick_at.x + 0.5, pick_at.y + 0.5, 0.2);
            if (!reference) {
                ASSERT_GT(max_value(image), 0.2) << "the object must be visible";
                reference = image;
                table_reference = table_image;
                reference_pick = pick;
                ASSERT_TRUE(pick.has_value());
                continue;
            }
            const double d = max_difference(image, *reference);
            std::cout << "[ measured ] " << storage.name << (projection == Projection::perspective ? " perspective" : " orthographic")
                      << ": max |difference| to identity " << d << "\n";
            EXPECT_LE(d, 1e-5) << storage.name;  // float rounding only: the rays are the same rays
            // Through the shade table: within the normal codes' bound of one another.
            EXPECT_LE(max_difference(table_image, *table_reference), 1.0 / 255) << storage.name << " table shading";
            ASSERT_TRUE(pick.has_value()) << storage.name;
            EXPECT_LT(glm::length(*pick - *reference_pick), 1e-3) << storage.name << ": picking returns world points";
            if (std::string(storage.name) == "flipped") {
                const Image ignored = render_once(world_scene(projection), without_orientation(*volume)).image;
                EXPECT_GT(max_difference(ignored, *reference), 0.05) << "the object must be asymmetric enough";
            }
        }
    }
}

TEST(Orientation, NrrdStoredFourWaysRendersTheSame) {
    expect_same_renders([](const test::TempDir& dir, const test::StoredGrid& g, int n) {
        const std::string path = dir.file("v" + std::to_string(n) + ".nrrd");
        test::write_nrrd_oriented(path, g, n % 2 ? "RAS" : "LPS");  // both spaces convert to LPS
        return path;
    }, false);
}

TEST(Orientation, NiftiStoredFourWaysRendersTheSame) {
    expect_same_renders([](const test::TempDir& dir, const test::StoredGrid& g, int n) {
        const std::string path = dir.file("v" + std::to_string(n) + ".nii");
        test::write_nifti_oriented(path, g, n % 2 == 1);  // sform and qform alternately
        return path;
    }, false);
}

TEST(Orientation, MetaImageStoredFourWaysRendersTheSame) {
    expect_same_renders([](const test::TempDir& dir, const test::StoredGrid& g, int n) {
        const std::string path = dir.file("v" + std::to_string(n) + ".mha");
        test::write_metaimage_oriented(path, g);
        return path;
    }, false);
}

TEST(Orientation, DicomStoredThreeWaysRendersTheSame) {
    expect_same_renders([](const test::TempDir& dir, const test::StoredGrid& g, int n) {
        const std::string folder = dir.file("series" + std::to_string(n));
        std::filesystem::create_directories(folder);
        test::write_dicom_oriented(folder, g);
        return folder;
    }, true);  // a DICOM series' k axis is row x column: right-handed grids only
}

// An oblique grid (no axis along the world's): the default camera frames the world box, and
// picking finds the ball's front where world geometry puts it, toward the world camera.
TEST(Orientation, ObliqueGridPicksTheBallWhereTheWorldSaysItIs) {
    const VolumePtr sphere = make_sphere_phantom({33, 33, 33});
    auto v = std::make_shared<Volume>(33, 33, 33, glm::dvec3(1.0), sphere->voxels(), sphere->source_type(), "oblique");
    PhysicalSpace space;
    const double a = 0.6, b = -0.4;
    const glm::dmat3 rz(std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1);
    const glm::dmat3 rx(1, 0, 0, 0, std::cos(b), std::sin(b), 0, -std::sin(b), std::cos(b));
    space.directions = rx * rz;
    space.origin = {100, -50, 20};
    v->set_physical_space(space);
    Scene s = testing::ambient_scene(32, 32);
    s.opacity_map = {OpacityPoints{{0.49, 0.0}, {0.5, 1.0}}, OpacityInterpolation::linear};
    s.camera.eye_dir = glm::normalize(glm::dvec3(1, -0.5, 0.3));
    s.camera.up = {0, 0, 1};
    const glm::dvec3 centre = space.world_from_grid(data_box(*v).centre());
    EXPECT_LT(glm::length(world_box(*v).centre() - centre), 1e-9);
    const auto hit = pick_surface(s, v, 16.0, 16.0);
    ASSERT_TRUE(hit.has_value());
    const glm::dvec3 d = *hit - centre;
    EXPECT_NEAR(glm::dot(d, s.camera.eye_dir), 0.5 * sphere_phantom_radius({33, 33, 33}), 0.75);
    EXPECT_NEAR(glm::length(d - s.camera.eye_dir * glm::dot(d, s.camera.eye_dir)), 0.0, 0.75);
}

}  // namespace
}  // namespace vs
