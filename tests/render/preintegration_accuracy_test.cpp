// Pre-integration against the reference on a sharp opacity band: coarse steps as accurate as fine ones.
#include <gtest/gtest.h>

#include <cstdio>

#include "test_support.h"

namespace vs {
namespace {

// Marschner-Lobb 128^3 at 128^2 with an opacity band 0.06 of the range wide around the
// mid value, coloured across its width.
Scene sharp_band_scene() {
    static const VolumePtr ml = make_marschner_lobb_phantom({128, 128, 128});
    Scene s;
    s.volume.data = ml;
    s.image.width = s.image.height = 128;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.4, -1, 0.6));
    const ValueRange r = ml->range();
    const double c = r.min + 0.5 * r.span(), w = 0.03 * r.span(), e = 0.002 * r.span();
    s.colour_map.explicit_keys() = {{c - w, {0.9, 0.3, 0.2}}, {c + w, {0.2, 0.5, 0.9}}};
    s.opacity_map = {OpacityPoints{{r.min, 0}, {c - w - e, 0}, {c - w, 0.5}, {c + w, 0.5}, {c + w + e, 0}, {r.max, 0}},
                     OpacityInterpolation::linear};
    s.matte.enabled = false;
    s.render.progressive = false;
    return s;
}

TEST(PreintegrationAccuracy, SharpBandAtCoarseStepsAgainstTheReference) {
    Scene ref = sharp_band_scene();
    ref.render.reference = true;
    const Image reference = render_once(ref).image;
    auto rmse = [&](double step, bool pre) {
        Scene s = sharp_band_scene();
        s.sampling.step = step;
        s.sampling.preintegrated = pre;
        const double e = compare_images(render_once(s).image, reference).rmse;
        std::printf("sharp band: step %.2f %s rmse %.3e\n", step, pre ? "pre-integrated" : "plain", e);
        return e;
    };
    const double plain_quarter = rmse(0.25, false);
    double pre_error[3];
    const double steps[3] = {2.0, 1.0, 0.5};
    for (int i = 0; i < 3; ++i) {
        pre_error[i] = rmse(steps[i], true);
        EXPECT_LT(pre_error[i], rmse(steps[i], false)) << "step " << steps[i];
    }
    // The aim: pre-integrated step 1 at least as accurate as plain step 0.25.
    EXPECT_LE(pre_error[1], plain_quarter);
    EXPECT_LT(pre_error[2], pre_error[0]);
}

}  // namespace
}  // namespace vs
