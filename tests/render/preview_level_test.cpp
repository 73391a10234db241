// The progressive preview from the half-resolution level: where it is used, its accuracy, and that the final image ignores it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/io/phantoms.h"
#include "core/render/preview_level.h"
#include "core/render/render_caches.h"
#include "core/volume/half_resolution.h"
#include "test_support.h"

namespace vs {
namespace {

using testing::ambient_scene;
using testing::constant_opacity;

// A progressive render's first level (stride 4) and its final image.
struct Levels {
    Image first, final_image;
};
Levels render_levels(const Scene& s, const VolumePtr& v, RenderCaches& caches) {
    CancelToken never;
    Levels out;
    out.final_image = render(s, v, caches, never, [&](const Image& im, const LevelReport& l) {
                          if (l.stride == 4) out.first = im;
                      }).image;
    return out;
}

// The pixels on the stride-4 grid, where the first level computed its values.
Image grid_pixels(const Image& im) {
    Image grid(im.width / 4, im.height / 4);
    for (int y = 0; y < grid.height; ++y)
        for (int x = 0; x < grid.width; ++x) grid.at(x, y) = im.at(4 * x, 4 * y);
    return grid;
}

TEST(PreviewLevel, IsBuiltForVolumesBetweenItsBounds) {
    auto volume = [](glm::ivec3 n) {
        return Volume::described(n, glm::dvec3(1), ScalarType::u8, "v", {0, 1}, {});
    };
    EXPECT_TRUE(PreviewLevel::worth_building(*make_uniform_phantom({128, 128, 128}, 1.0f)));
    EXPECT_FALSE(PreviewLevel::worth_building(*make_uniform_phantom({127, 128, 128}, 1.0f)));  // under 2^21 voxels
    EXPECT_FALSE(PreviewLevel::worth_building(*make_uniform_phantom({9000, 16, 15}, 1.0f)));  // an axis under 16
    EXPECT_FALSE(PreviewLevel::worth_building(*volume({256, 256, 256})));  // voxels held elsewhere
}

// A level is kept for the volume drawn last only: opening a volume that gets none drops the
// previous volume's.
TEST(PreviewLevel, OnlyTheLastVolumesLevelIsKept) {
    RenderCachesImpl caches;
    const VolumePtr big = make_uniform_phantom({128, 128, 128}, 1.0f);
    const VolumePtr small = make_uniform_phantom({32, 32, 32}, 1.0f);
    const PreviewLevel* level = caches.preview_level(*big, GradientMethod::central, GradientStorage::cells);
    ASSERT_NE(level, nullptr);
    EXPECT_EQ(level->volume->dims(), glm::ivec3(64, 64, 64));
    EXPECT_EQ(caches.preview_level(*big, GradientMethod::central, GradientStorage::cells), level);  // kept
    EXPECT_EQ(caches.preview_level(*small, GradientMethod::central, GradientStorage::cells), nullptr);
    EXPECT_EQ(caches.preview_level_bytes(), 0u);
}

// Rays along +y through a uniform 128^3 slab: 127 voxel steps of opacity a0 whatever the
// step, so the preview (twice the step, half the resolution) must give the closed form too.
TEST(PreviewLevel, UniformSlabPreviewMatchesTheClosedForm) {
    const VolumePtr v = make_uniform_phantom({128, 128, 128}, 3.0f);
    ASSERT_TRUE(PreviewLevel::worth_building(*v));
    for (const bool cache : {true, false}) {
        Scene s = ambient_scene(32, 32);
        s.camera.eye_dir = {0, -1, 0};
        s.camera.up = {0, 0, 1};
        s.camera.height = 100.0;  // every pixel's ray inside the box's x-z extent
        s.opacity_map = constant_opacity(0.02);
        s.render.cache = cache;
        s.render.progressive = true;
        RenderCaches caches;
        const Levels l = render_levels(s, v, caches);
        const double expected = 1.0 - std::pow(0.98, 127.0);
        for (int y = 0; y < 32; y += 4)
            for (int x = 0; x < 32; x += 4) {
                ASSERT_NEAR(l.first.at(x, y).x, expected, 1e-4) << "cache " << cache << " at " << x << ", " << y;
                ASSERT_NEAR(l.final_image.at(x, y).x, expected, 1e-4);
            }
    }
}

// On structured data the preview is an approximation of the final pixels (so it really comes
// from the coarse level), close to them; the final image is exactly the non-progressive one.
TEST(PreviewLevel, PreviewIsCloseToTheFinalImageWhichItDoesNotChange) {
    const VolumePtr v = make_marschner_lobb_phantom({128, 128, 128});
    for (const bool cache : {true, false}) {
        Scene s;
        s.image.width = s.image.height = 64;
        s.camera.eye_dir = glm::normalize(glm::dvec3(0.4, -0.9, 0.2));
        s.opacity_map.explicit_points() = {{0, 0}, {0.35, 0}, {0.5, 0.4}, {0.65, 0}, {1, 0}};
        s.matte.seeds = {{{90, 70, 64}, 25}};
        s.render.cache = cache;
        s.render.progressive = true;
        RenderCaches caches;
        const Levels l = render_levels(s, v, caches);
        const ImageError e = compare_images(grid_pixels(l.first), grid_pixels(l.final_image));
        std::printf("cache %d: preview against the final grid pixels: max %.3g, rms %.3g\n", int(cache), e.max_abs,
                    e.rmse);
        EXPECT_GT(e.max_abs, 1e-3);  // not the final pixels: the coarse level's
        EXPECT_LT(e.rmse, 0.05);
        Scene once = s;
        once.render.progressive = false;
        EXPECT_EQ(compare_images(l.final_image, render_once(once, v).image).max_abs, 0.0);
    }
}

// The preview's setup is the frame's with the samples moved to the coarse grid; frames it
// cannot serve (the reference, or no level for the volume) get none.
TEST(PreviewLevel, SetupSamplesTheCoarseGridAtTwiceTheStep) {
    const VolumePtr v = make_marschner_lobb_phantom({128, 128, 128});
    const RenderSetup frame = *make_render_setup(Scene{}, v);
    PreviewLevel level;
    level.volume = half_resolution(*v);
    const std::optional<RenderSetup> p = preview_setup(frame, &level);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->spacing, 2.0 * frame.spacing);
    EXPECT_EQ(p->voxel_offset, glm::vec3(0.25f));  // coarse voxel i at fine voxel 2i + 0.5
    EXPECT_EQ(p->step, 2.0 * frame.step);
    EXPECT_EQ(p->step_voxels, 2.0 * frame.step_voxels);
    EXPECT_EQ(p->voxel_step, frame.voxel_step);  // opacity per unit length unchanged
    EXPECT_EQ(p->box.lo, frame.box.lo);
    EXPECT_EQ(p->box.hi, frame.box.hi);  // the same rays
    EXPECT_FALSE(preview_setup(frame, nullptr).has_value());
    RenderSetup reference = frame;
    reference.reference = true;
    EXPECT_FALSE(preview_setup(reference, &level).has_value());
}

}  // namespace
}  // namespace vs
