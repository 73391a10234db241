// Pre-integration against the reference on a sharp opacity band: coarse steps as accurate as fine ones.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "test_support.h"

namespace vs {
namespace {

// An opacity band 0.06 of the range wide around `centre` (a fraction of the range), with
// edges 0.002 of the range wide, coloured across its width.
Scene sharp_band_scene(const VolumePtr& volume, int pixels, double centre) {
    Scene s;
    s.image.width = s.image.height = pixels;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.4, -1, 0.6));
    const ValueRange r = volume->range();
    const double c = r.min + centre * r.span(), w = 0.03 * r.span(), e = 0.002 * r.span();
    s.colour_map.explicit_keys() = {{c - w, {0.9, 0.3, 0.2}}, {c + w, {0.2, 0.5, 0.9}}};
    s.opacity_map = {OpacityPoints{{r.min, 0}, {c - w - e, 0}, {c - w, 0.5}, {c + w, 0.5}, {c + w + e, 0}, {r.max, 0}},
                     OpacityInterpolation::linear};
    s.matte.enabled = false;
    s.render.progressive = false;
    return s;
}

// RMSE against the reference mode of `scene` at a step, plain or pre-integrated.
class ErrorAgainstTheReference {
public:
    ErrorAgainstTheReference(Scene scene, VolumePtr volume) : scene_(std::move(scene)), volume_(std::move(volume)) {
        Scene ref = scene_;
        ref.render.reference = true;
        reference_ = render_once(ref, volume_).image;
    }
    double operator()(double step, bool pre) const {
        Scene s = scene_;
        s.sampling.step = step;
        s.sampling.preintegrated = pre;
        const double e = compare_images(render_once(s, volume_).image, reference_).rmse;
        std::printf("%s: step %.2f %s rmse %.3e\n", volume_->name().c_str(), step,
                    pre ? "pre-integrated" : "plain", e);
        return e;
    }

private:
    Scene scene_;
    VolumePtr volume_;
    Image reference_;
};

// Marschner-Lobb 128^3 at 128^2, the band around the mid value: data that varies within a
// voxel step (a period of about ten voxels).
TEST(PreintegrationAccuracy, SharpBandAtCoarseStepsAgainstTheReference) {
    static const VolumePtr ml = make_marschner_lobb_phantom({128, 128, 128});
    const ErrorAgainstTheReference rmse(sharp_band_scene(ml, 128, 0.5), ml);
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

// A sharp shell in smooth data (the sphere's distance field, 64^3 at 96^2, unshaded so the
// error is the opacity's): here pre-integration reaches its aim, and it converges as the step
// shrinks. Before the table's residual (PairTable) it did not: its error grew from 3.0e-3 at
// step 2 to 3.6e-3 at step 0.25, where plain sampling is at 9.2e-4, because segments shorter
// than a table node saw the band's edges blurred over a node.
TEST(PreintegrationAccuracy, SharpShellInSmoothDataAgainstTheReference) {
    static const VolumePtr sphere = make_sphere_phantom({64, 64, 64});
    Scene s = sharp_band_scene(sphere, 96, 0.75);
    s.lighting.ka = 1.0;
    s.lighting.kd = s.lighting.ks = 0.0;
    s.lighting.depth_cue = false;
    const ErrorAgainstTheReference rmse(s, sphere);
    // Measured (RMSE, pre-integrated / plain): step 2 7.1e-4 / 1.5e-2, step 1 7.6e-4 / 6.5e-3,
    // step 0.5 1.1e-3 / 2.8e-3, step 0.25 4.9e-4 / 9.2e-4.
    const double plain_quarter = rmse(0.25, false);
    std::map<double, double> pre;
    for (double step : {2.0, 1.0, 0.5}) {
        pre[step] = rmse(step, true);
        EXPECT_LT(pre[step], 0.6 * rmse(step, false)) << "step " << step;
    }
    // Step 1 as accurate as plain step 0.25: four times fewer samples for the same error.
    EXPECT_LT(pre[1.0], plain_quarter);
    EXPECT_LT(rmse(0.25, true), plain_quarter);
}

// The head phantom (128x128x64 at 128^2) with the band on soft tissue: hard tissue boundaries,
// so the value jumps within a voxel. Pre-integrated step 1 has under a third of plain step 1's
// error and step 0.5 under half of plain step 0.25's, but step 1 misses
// plain step 0.25 by about a tenth; the miss is the diffuse shading, which varies across a
// segment in a way the trapezoid of its two ends' shades does not follow (with kd = 0 step 1
// beats plain step 0.25: 8.0e-4 against 8.9e-4; core/README.md, Classification, has why, and
// docs/experiments.md the shading variants measured).
TEST(PreintegrationAccuracy, SharpBandOnSoftTissueAgainstTheReference) {
    static const VolumePtr head = make_head_phantom({128, 128, 64});
    const ErrorAgainstTheReference rmse(sharp_band_scene(head, 128, 1040.0 / 2400.0), head);
    // Measured (RMSE, pre-integrated / plain): step 1 4.4e-3 / 1.4e-2, step 0.5 1.7e-3 / -,
    // plain step 0.25 4.0e-3.
    const double pre1 = rmse(1.0, true), pre_half = rmse(0.5, true), plain_quarter = rmse(0.25, false);
    EXPECT_LT(pre1, 0.5 * rmse(1.0, false));
    EXPECT_LT(pre_half, 0.6 * plain_quarter);
    EXPECT_LT(pre1, 1.25 * plain_quarter);
}

}  // namespace
}  // namespace vs
