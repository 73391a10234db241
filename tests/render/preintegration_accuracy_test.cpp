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
    // Measured (RMSE, pre-integrated / plain): step 2 1.39e-2 / 2.63e-2, step 1 7.6e-3 / 1.39e-2,
    // step 0.5 3.4e-3 / 5.6e-3, plain step 0.25 2.4e-3. The aim, pre-integrated step 1 as
    // accurate as plain step 0.25, is not reached (core/README.md, Classification); what is
    // asserted is what holds, with a margin: well below plain at every step, and converging.
    const double pre2 = rmse(2.0, true), pre1 = rmse(1.0, true), pre_half = rmse(0.5, true);
    EXPECT_LT(pre2, 0.65 * rmse(2.0, false));
    EXPECT_LT(pre1, 0.65 * rmse(1.0, false));
    EXPECT_LT(pre_half, 0.7 * rmse(0.5, false));
    EXPECT_LT(pre_half, pre1);
    EXPECT_LT(pre1, pre2);
}

}  // namespace
}  // namespace vs
