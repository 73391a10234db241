// The first seed's defaults make its region stand out: measured in a render as the mean
// luminance inside the seed's screen footprint against the mean over the rest of the head.
#include <cmath>

#include <gtest/gtest.h>

#include "core/render/picking.h"
#include "core/render/renderer.h"
#include "core/view/camera.h"
#include "test_support.h"
#include "ui/session/first_seed.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

struct Contrast {
    double inside = 0.0, outside = 0.0;
    double ratio() const { return inside / std::max(outside, 1e-9); }
};

// Mean luminance of `im` inside the seed's projected sphere and over the other pixels where
// `head` (the unmatted render) shows something.
Contrast footprint_contrast(const Scene& s, const Image& im, const Image& head) {
    const Camera cam(s.camera, s.image.width, s.image.height, data_box(*small_head()));
    const Seed& seed = s.matte.seeds.at(0);
    double x = 0, y = 0;
    cam.project(seed.position, x, y);
    const double r = seed.radius / cam.pixel_size_at(seed.position);
    auto lum = [](glm::vec3 c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; };
    double in = 0, out = 0;
    int n_in = 0, n_out = 0;
    for (int j = 0; j < im.height; ++j)
        for (int i = 0; i < im.width; ++i) {
            if (lum(head.at(i, j)) < 0.02) continue;  // background: nothing to dim
            const bool inside = std::hypot(i + 0.5 - (x + 0.5), j + 0.5 - (y + 0.5)) <= r;
            (inside ? in : out) += lum(im.at(i, j));
            ++(inside ? n_in : n_out);
        }
    return {in / std::max(n_in, 1), out / std::max(n_out, 1)};
}

TEST(FirstSeed, ItsRegionStandsOutInTheDefaultView) {
    Scene s = small_head_scene(96);
    s.colour_map.explicit_keys() = {{0, {0.5, 0.5, 0.5}}, {2400, {1, 1, 1}}};  // luminance follows opacity
    const VolumePtr& volume = small_head();
    const Image head = render_once(s, volume).image;
    // Planted as a ctrl-click would: on the displayed surface under the view's centre.
    const auto p = pick_displayed_surface(s, volume, 48.0, 48.0);
    ASSERT_TRUE(p.has_value());
    SeedTool tool = seed_tool_for(s, *volume);
    ASSERT_TRUE(apply_first_seed_defaults(s, *volume, tool));
    add_seed(s, tool, *p);
    EXPECT_NEAR(s.matte.seeds[0].radius, kFirstSeedViewFraction * view_height(s, *volume), 1e-9);
    const Contrast c = footprint_contrast(s, render_once(s, volume).image, head);
    EXPECT_GT(c.ratio(), 2.0) << "inside " << c.inside << " outside " << c.outside;

    // The scene's matte (mn 0.2, mx 1) and the seed tool's radius (a tenth of the diagonal),
    // which apply_first_seed_defaults replaces, make the region stand out less.
    Scene plain = s;
    plain.matte.mn = 0.2;
    plain.matte.mx = 1.0;
    plain.matte.seeds[0].radius = 0.1 * glm::length(volume->world_extent());
    const Contrast o = footprint_contrast(plain, render_once(plain, volume).image, head);
    EXPECT_LT(o.ratio(), c.ratio()) << "inside " << o.inside << " outside " << o.outside;
}

TEST(FirstSeed, OnlyTheFirstSeedChangesTheMatte) {
    Scene s = small_head_scene(32);
    s.matte.seeds = {{{0, 0, 0}, 5.0}};
    s.matte.mn = 0.3;
    SeedTool tool{0, 5.0};
    EXPECT_FALSE(apply_first_seed_defaults(s, *small_head(), tool));
    EXPECT_EQ(s.matte.mn, 0.3);
    EXPECT_EQ(tool.new_radius, 5.0);
}

}  // namespace
}  // namespace vs::testing
