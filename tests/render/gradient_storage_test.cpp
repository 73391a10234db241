// Rendering with on-the-fly gradients: as accurate as the cells against the reference, and every cached path as exact as with cells.
#include <gtest/gtest.h>

#include "core/io/phantoms.h"
#include "test_support.h"

namespace vs {
namespace {

Scene with_storage(Scene s, GradientStorage storage) {
    s.sampling.gradient_storage = storage;
    return s;
}

// Shaded Marschner-Lobb, whose image depends on the gradients everywhere.
const VolumePtr& ml() {
    static const VolumePtr ml = make_marschner_lobb_phantom({41, 41, 41});
    return ml;
}

Scene marschner_lobb_scene() {
    Scene s;
    s.image.width = s.image.height = 48;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.3, -1, 0.5));
    s.colour_map.explicit_keys() = {{0, {1, 0.9, 0.7}}, {1, {1, 0.9, 0.7}}};
    s.opacity_map.explicit_points() = {{0, 0}, {0.45, 0}, {0.5, 0.6}, {0.55, 0}, {1, 0}};
    s.matte.enabled = false;
    s.render.progressive = false;
    return s;
}

// The head with a seed (enhancement, desaturation) and a cut: the general composite paths.
Scene matte_head() {
    Scene s = testing::small_head_scene(48);
    s.matte.enabled = true;
    s.matte.desaturate = true;
    s.matte.seeds = {{{32, 32, 16}, 14}};
    s.cut.enabled = true;
    return with_storage(s, GradientStorage::on_the_fly);
}

TEST(GradientStorageRender, OnTheFlyNoWorseThanCellsAgainstTheReference) {
    for (const GradientMethod m : {GradientMethod::central, GradientMethod::sobel}) {
        Scene s = marschner_lobb_scene();
        s.sampling.gradient = m;
        Scene ref = s;
        ref.render.reference = true;
        const Image reference = render_once(ref, ml()).image;
        auto rmse = [&](GradientStorage g) { return compare_images(render_once(with_storage(s, g), ml()).image, reference).rmse; };
        const double cells = rmse(GradientStorage::cells);
        const double fly = rmse(GradientStorage::on_the_fly);
        // Both errors are mostly the float path's step and cache quantisation, which the two
        // share; the cells add their gradient quantisation, the on-the-fly path only float rounding.
        EXPECT_LE(fly, cells * (1.0 + 1e-3)) << (m == GradientMethod::sobel ? "sobel" : "central");
        EXPECT_GT(cells, 0.0);
    }
}

TEST(GradientStorageRender, ChangingTheStorageResamples) {
    RenderCaches caches;
    CancelToken never;
    Scene s = marschner_lobb_scene();
    render(with_storage(s, GradientStorage::cells), ml(), caches, never);
    const RenderResult fly = render(with_storage(s, GradientStorage::on_the_fly), ml(), caches, never);
    EXPECT_EQ(fly.stats.path, RenderPath::fresh);
    const Image uncached = testing::uncached_image(with_storage(s, GradientStorage::on_the_fly), ml());
    EXPECT_LT(compare_images(fly.image, uncached).max_abs, 1.0 / 255);
}

TEST(GradientStorageRender, CachedRecompositeMatchesFreshOnTheFly) {
    // As with cells: fresh and cached differ only by the sample cache's quantisation.
    testing::expect_recomposite_matches_fresh(matte_head(), testing::small_head(), 0.3, 0.5);
}

TEST(GradientStorageRender, OverlayEqualsAFullRecompositeOnTheFly) {
    Scene base = matte_head();
    Scene moved = base;
    moved.matte.seeds = {{{28, 36, 14}, 12}};
    testing::expect_overlay_equals_recomposite(base, moved, testing::small_head());
}

TEST(GradientStorageRender, ProgressiveAndSkippingStayExactOnTheFly) {
    Scene s = matte_head();
    const Image direct = render_once(s, testing::small_head()).image;
    Scene progressive = s;
    progressive.render.progressive = true;
    EXPECT_LT(compare_images(render_once(progressive, testing::small_head()).image, direct).max_abs, 1.0 / 255);
    Scene plain = s;
    plain.matte.enabled = false;
    plain.sampling.step = 2.0;
    const Image plain_image = render_once(plain, testing::small_head()).image;
    EXPECT_LT(compare_images(plain_image, testing::uncached_image(plain, testing::small_head())).max_abs, 1.0 / 255);
}

}  // namespace
}  // namespace vs
