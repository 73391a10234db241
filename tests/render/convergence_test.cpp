// Reference mode as the yardstick: error against it falls as the step falls (Marschner-Lobb).
#include <gtest/gtest.h>

#include "core/scene_file/scene_volume.h"
#include "test_support.h"

namespace vs {
namespace {

Scene ml_scene() {
    Scene s;
    s.image.width = s.image.height = 48;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.4, -1, 0.6));
    s.colour_map.explicit_keys() = {{0, {0.2, 0.3, 0.9}}, {0.5, {0.9, 0.9, 0.9}}, {1, {1, 0.4, 0.1}}};
    s.opacity_map = {OpacityPoints{{0, 0}, {0.4, 0}, {0.55, 0.3}, {0.7, 0.0}, {1, 0.0}}, OpacityInterpolation::monotone_cubic};
    s.matte.enabled = false;
    s.render.progressive = false;
    return s;
}

TEST(Convergence, ErrorAgainstReferenceFallsWithTheStep) {
    const VolumePtr ml = make_marschner_lobb_phantom({41, 41, 41});
    Scene ref = ml_scene();
    ref.render.reference = true;
    const Image reference = render_once(ref, ml).image;
    std::vector<double> errors;
    for (double step : {2.0, 1.0, 0.5, 0.25}) {
        Scene s = ml_scene();
        s.sampling.step = step;
        errors.push_back(compare_images(render_once(s, ml).image, reference).rmse);
    }
    for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]) << "step index " << i;
    EXPECT_LT(errors.back(), errors.front() / 4);
    EXPECT_LT(errors.back(), 1.0 / 255);
}

TEST(Convergence, DefaultHeadSceneIsWithinTheAccuracyBudget) {
    // The accuracy budget: RMSE <= 1/255 against the reference at default settings (at a small image to
    // keep the reference affordable).
    Scene s = default_scene();
    const VolumePtr head = load_scene_volume(s);
    s.image.width = s.image.height = 48;
    Scene ref = s;
    ref.render.reference = true;
    const ImageError e = compare_images(render_once(s, head).image, render_once(ref, head).image);
    EXPECT_LT(e.rmse, 1.0 / 255) << "max abs " << e.max_abs;
}

}  // namespace
}  // namespace vs
