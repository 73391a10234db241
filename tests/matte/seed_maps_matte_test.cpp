// Seeds with their own maps and cuts that remove, against numerical line integrals of the blend
// (core/README.md, "Seeds with their own maps" and "Cuts that remove").
#include <gtest/gtest.h>

#include <functional>

#include "core/matte/matte.h"
#include "matte_slab.h"

namespace vs {
namespace {

// The slab of matte_slab.h; path 0: fresh without the cache, 1: the cache's fill, 2: the reference mode.
constexpr double kA0 = testing::kSlabA0, kA1 = 0.2;
const glm::dvec3 kSeed = testing::kSlabSeed;
constexpr double kR = 10.0;
using testing::slab;

Scene base_scene(int path) {
    Scene s = testing::slab_matte_scene(path == 1);
    s.render.reference = path == 2;
    return s;
}

ColourMapSettings constant_colour(glm::dvec3 c) { return {ColourKeys{{-1e9, c}, {1e9, c}}, ColourSpace::rgb}; }

// The classification (rgb, opacity per dt0 after the matte) at a point.
using Classification = std::function<glm::dvec4(glm::dvec3)>;

// The composite along the ray of pixel (px, py), integrated finely, front to back.
glm::dvec3 line_integral(int px, int py, const Classification& at) {
    const double x = 15.5 + (px + 0.5 - 16), z = 15.5 - (py + 0.5 - 16);
    const int n = 100000;
    const double dt = 63.0 / n;
    glm::dvec3 colour(0.0);
    double trans = 1.0;
    for (int i = 0; i < n; ++i) {
        const glm::dvec4 c = at({x, (i + 0.5) * dt, z});
        const double alpha = 1.0 - std::pow(1.0 - std::clamp(c.w, 0.0, 1.0), dt);
        colour += glm::dvec3(c) * (trans * alpha);
        trans *= 1.0 - alpha;
    }
    return colour;
}

double beta(glm::dvec3 p, glm::dvec3 s, double r) { return seed_falloff(glm::length(p - s), r); }

void expect_pixels(const Scene& s, const Classification& at, std::initializer_list<int> offsets) {
    const Image im = render_once(s, slab()).image;
    for (int dx : offsets) {
        const glm::dvec3 expected = line_integral(16 + dx, 16, at);
        const glm::vec3 got = im.at(16 + dx, 16);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 2e-3) << "dx " << dx << " channel " << c;
    }
}

// 0: fresh without the cache, 1: the cache's fill, 2: the reference mode.
class SeedMapsIntegral : public ::testing::TestWithParam<int> {};

TEST_P(SeedMapsIntegral, ASeedsOwnOpacityBlendsByItsWeight) {
    Scene s = base_scene(GetParam());
    s.matte.seeds[0].opacity_map = testing::constant_opacity(kA1);
    expect_pixels(s, [&](glm::dvec3 p) {
        const double w = beta(p, kSeed, kR);
        const double gamma = 0.2 + 1.4 * w;
        return glm::dvec4(1, 1, 1, gamma * ((1 - w) * kA0 + w * kA1));
    }, {0, 4, 8, 12});
}

TEST_P(SeedMapsIntegral, ASeedsOwnColourIsBlendedByOpacity) {
    Scene s = base_scene(GetParam());
    s.matte.seeds[0].opacity_map = testing::constant_opacity(kA1);
    s.matte.seeds[0].colour_map = constant_colour({1, 0, 0});
    expect_pixels(s, [&](glm::dvec3 p) {
        const double w = beta(p, kSeed, kR);
        const double a = (1 - w) * kA0 + w * kA1;
        const double red = 1.0, other = (1 - w) * kA0 / a;  // white from the global share only
        return glm::dvec4(red, other, other, (0.2 + 1.4 * w) * a);
    }, {0, 5, 9});
}

TEST_P(SeedMapsIntegral, OverlappingSeedsWithAndWithoutMapsShareTheBlend) {
    Scene s = base_scene(GetParam());
    const glm::dvec3 second = kSeed + glm::dvec3(6, 4, 0);
    s.matte.seeds[0].opacity_map = testing::constant_opacity(kA1);
    s.matte.seeds.push_back({second, 8.0});  // on the global maps
    expect_pixels(s, [&](glm::dvec3 p) {
        const double w1 = beta(p, kSeed, kR), w2 = beta(p, second, 8.0);
        const double b = std::max(w1, w2), sum = w1 + w2;
        const double a_seed = sum > 0 ? (w1 * kA1 + w2 * kA0) / sum : kA0;
        return glm::dvec4(1, 1, 1, (0.2 + 1.4 * b) * ((1 - b) * kA0 + b * a_seed));
    }, {0, 3, 6, 9, 12});
}

// gamma with the cut's floor f: base = mn + (f - mn) C, gamma = base + (mx - base) B.
double gamma_with_floor(double b, double c, double f) {
    const double base = 0.2 + (f - 0.2) * c;
    return base + (1.6 - base) * b;
}

// The cut's factors for a plane through kSeed with normal n and ramp r_cut.
struct CutAt {
    double w, c;
};
CutAt cut_at(glm::dvec3 p, glm::dvec3 n, double r_cut) {
    const double b = beta(p, kSeed, kR);
    const double delta = glm::dot(p - kSeed, n);
    const double cut = delta < 0 ? seed_falloff(-delta, r_cut) : 1.0;
    return {b * cut, b * (1 - cut)};
}

TEST_P(SeedMapsIntegral, FloorZeroRemovesWhatLiesInFrontOfThePlane) {
    Scene s = base_scene(GetParam());
    s.cut.enabled = true;
    s.cut.normal = {0, 1, 0};
    s.cut.r_cut = 3.0;
    s.cut.floor = 0.0;
    expect_pixels(s, [&](glm::dvec3 p) {
        const CutAt k = cut_at(p, {0, 1, 0}, 3.0);
        return glm::dvec4(1, 1, 1, gamma_with_floor(k.w, k.c, 0.0) * kA0);
    }, {0, 4, 8});
}

TEST_P(SeedMapsIntegral, FacingTheViewerIgnoresTheNormalAndASeedsOwnNormalWins) {
    Scene viewer = base_scene(GetParam());
    viewer.cut.enabled = true;
    viewer.cut.normal = {1, 0, 0};  // ignored: the camera looks along +y
    viewer.cut.facing = CutFacing::viewer;
    viewer.cut.r_cut = 3.0;
    viewer.cut.floor = 0.1;
    Scene own = viewer;
    own.cut.facing = CutFacing::normal;
    own.matte.seeds[0].cut_normal = glm::dvec3(0, 2, 0);  // normalised
    for (const Scene* s : {&viewer, &own})
        expect_pixels(*s, [&](glm::dvec3 p) {
            const CutAt k = cut_at(p, {0, 1, 0}, 3.0);
            return glm::dvec4(1, 1, 1, gamma_with_floor(k.w, k.c, 0.1) * kA0);
        }, {0, 6});
}

TEST_P(SeedMapsIntegral, EachSeedCutsWithItsOwnPlane) {
    Scene s = base_scene(GetParam());
    const glm::dvec3 second = kSeed + glm::dvec3(8, 0, 0);
    s.matte.seeds.push_back({second, kR, std::nullopt, std::nullopt, glm::dvec3(1, 0, 0)});
    s.cut.enabled = true;
    s.cut.normal = {0, 1, 0};
    s.cut.r_cut = 2.0;
    s.cut.floor = 0.0;
    expect_pixels(s, [&](glm::dvec3 p) {
        const CutAt a = cut_at(p, {0, 1, 0}, 2.0);
        const double b2 = beta(p, second, kR), d2 = glm::dot(p - second, glm::dvec3(1, 0, 0));
        const double cut2 = d2 < 0 ? seed_falloff(-d2, 2.0) : 1.0;
        const double b = std::max(a.w, b2 * cut2), c = std::max(a.c, b2 * (1 - cut2));
        return glm::dvec4(1, 1, 1, gamma_with_floor(b, c, 0.0) * kA0);
    }, {0, 4, 8, 12});
}

INSTANTIATE_TEST_SUITE_P(FreshCachedReference, SeedMapsIntegral, ::testing::Values(0, 1, 2));

TEST(SeedMapsSupport, WithAFloorOtherThanMnTheWholeSphereCounts) {
    Scene s = base_scene(0);
    s.cut.enabled = true;
    s.cut.normal = {0, 1, 0};
    s.cut.r_cut = 1.0;
    Matte m = Matte::from_scene(s, 1.0);
    const Ray ray{{16, 0, 15}, {0, 1, 0}};
    double t0, t1;
    ASSERT_TRUE(m.support(ray, m.seeds[0], t0, t1));
    EXPECT_NEAR(t0, kSeed.y - 1.0, 1e-9);  // the paper's cut: only r_cut in front of the plane
    s.cut.floor = 0.0;
    m = Matte::from_scene(s, 1.0);
    ASSERT_TRUE(m.support(ray, m.seeds[0], t0, t1));
    EXPECT_NEAR(t0, kSeed.y - kR, 1e-9);
    s.cut.floor = s.matte.mn;  // the paper's floor stated explicitly
    m = Matte::from_scene(s, 1.0);
    ASSERT_TRUE(m.support(ray, m.seeds[0], t0, t1));
    EXPECT_NEAR(t0, kSeed.y - 1.0, 1e-9);
}

}  // namespace
}  // namespace vs
