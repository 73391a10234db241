// Opacity maps: splines stay in [0, 1] for adversarial points; templates and presets.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/maps/map_resolve.h"
#include "core/maps/opacity_presets.h"
#include "core/maps/opacity_templates.h"
#include "core/maps/transfer_function.h"

namespace vs {
namespace {

// The curve sampled densely across and beyond the range, with both interpolations.
void expect_in_unit_interval(std::vector<OpacityPoint> points, ValueRange range, const std::string& what) {
    for (auto interpolation : {OpacityInterpolation::linear, OpacityInterpolation::monotone_cubic}) {
        const OpacityFunction f({points, interpolation}, range);
        const double lo = range.min - 0.5 * range.span() - 1, hi = range.max + 0.5 * range.span() + 1;
        for (int i = 0; i <= 20000; ++i) {
            const double a = f(lo + (hi - lo) * i / 20000.0);
            ASSERT_TRUE(a >= 0.0 && a <= 1.0) << what << ": " << a << " at sample " << i;
        }
    }
}

TEST(OpacitySpline, StaysInRangeForAdversarialPoints) {
    const ValueRange r{0, 100};
    expect_in_unit_interval({{10, 1}, {10, 0}, {10, 1}, {20, 1}, {20, 0}, {30, 1}}, r, "duplicates");
    expect_in_unit_interval({{90, 0}, {10, 1}, {50, 0}, {30, 1}, {70, 1}, {11, 0}}, r, "unsorted");
    expect_in_unit_interval({{-500, 1}, {-400, 0}, {400, 1}, {500, 0}}, r, "outside the value range");
    expect_in_unit_interval({{0, 0}, {1e-9, 1}, {2e-9, 0}, {50, 1}, {50 + 1e-9, 0}}, r, "near-duplicate values");
    expect_in_unit_interval({{0, 2.0}, {10, -1.0}, {20, std::numeric_limits<double>::quiet_NaN()}, {30, 1e300}},
                            r, "opacities outside [0, 1] and NaN");
    expect_in_unit_interval({{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}, {5, 1}}, r, "zig-zag");
}

TEST(OpacitySpline, MonotoneCubicDoesNotOvershootASharpStep) {
    // A step next to a plateau: an ordinary cubic spline rings above 1 and below 0 here.
    const OpacityFunction f({OpacityPoints{{0, 0}, {10, 0}, {11, 1}, {20, 1}}, OpacityInterpolation::monotone_cubic}, {0, 20});
    for (int i = 0; i <= 2000; ++i) {
        const double v = 20.0 * i / 2000, a = f(v);
        if (v <= 10) { EXPECT_EQ(a, 0.0) << v; }
        if (v >= 11) { EXPECT_EQ(a, 1.0) << v; }
    }
}

const OpacityTemplate& shape(const char* name) {
    const OpacityTemplate* t = find_opacity_template(name);
    if (!t) throw std::runtime_error(std::string("no template ") + name);
    return *t;
}

void expect_points(const std::vector<OpacityPoint>& got, const std::vector<OpacityPoint>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_DOUBLE_EQ(got[i].value, want[i].value) << "point " << i;
        EXPECT_DOUBLE_EQ(got[i].alpha, want[i].alpha) << "point " << i;
    }
}

TEST(OpacityTemplate, EachTemplateGeneratesItsPoints) {
    const ValueRange r{0, 1000};
    expect_points(template_points(shape("ramp"), {{"lo", 100}, {"hi", 300}, {"opacity", 0.5}}, r),
                  {{100, 0}, {300, 0.5}});
    expect_points(template_points(shape("tent"), {{"centre", 400}, {"width", 100}, {"opacity", 0.7}}, r),
                  {{350, 0}, {400, 0.7}, {450, 0}});
    expect_points(template_points(shape("trapezoid"), {{"lo", 400}, {"hi", 600}, {"edge", 50}, {"opacity", 0.6}}, r),
                  {{350, 0}, {400, 0.6}, {600, 0.6}, {650, 0}});
    expect_points(template_points(shape("window-level"), {{"centre", 500}, {"width", 200}, {"opacity", 1}}, r),
                  {{400, 0}, {600, 1}});
    const auto g = template_points(shape("gaussian"), {{"centre", 500}, {"sigma", 20}, {"opacity", 0.8}}, r);
    ASSERT_EQ(g.size(), 17u);
    EXPECT_EQ(g.front().value, 420.0);
    EXPECT_EQ(g.front().alpha, 0.0);
    EXPECT_EQ(g.back().value, 580.0);
    EXPECT_EQ(g.back().alpha, 0.0);
    EXPECT_DOUBLE_EQ(g[8].value, 500.0);
    EXPECT_DOUBLE_EQ(g[8].alpha, 0.8);
    EXPECT_NEAR(g[10].alpha, 0.8 * std::exp(-0.5), 1e-12);  // one sigma
    // Through the monotone cubic, the curve follows the bell between the points.
    const OpacityFunction f({g, OpacityInterpolation::monotone_cubic}, r);
    for (double x = 440; x <= 560; x += 1.0)
        EXPECT_NEAR(f(x), 0.8 * std::exp(-0.5 * std::pow((x - 500) / 20, 2)), 0.01) << x;
}

TEST(OpacityTemplate, MissingParametersDefaultFromTheRange) {
    const TemplateParams p = complete_params(shape("tent"), {{"opacity", 0.3}}, {1000, 3000});
    EXPECT_EQ(p.at("centre"), 2000.0);
    EXPECT_EQ(p.at("width"), 400.0);
    EXPECT_EQ(p.at("opacity"), 0.3);
    // A constant volume still gets a usable width.
    EXPECT_GT(complete_params(shape("gaussian"), {}, {5, 5}).at("sigma"), 0.0);
}

TEST(OpacityTemplate, DegenerateShapesKeepAllTheirPoints) {
    // hi below lo would merge or reorder points; it becomes a step at lo instead.
    const auto p = template_points(shape("ramp"), {{"lo", 500}, {"hi", 100}, {"opacity", 1}}, {0, 1000});
    const OpacityFunction f({p, OpacityInterpolation::linear}, {0, 1000});
    ASSERT_EQ(f.points().size(), 2u);
    EXPECT_EQ(f(499), 0.0);
    EXPECT_EQ(f(501), 1.0);
}

TEST(OpacityTemplate, ParameterProblemsAreNamed) {
    EXPECT_FALSE(template_param_problem(shape("tent"), "width", 10));
    EXPECT_NE(template_param_problem(shape("tent"), "width", 0)->find("> 0"), std::string::npos);
    EXPECT_NE(template_param_problem(shape("tent"), "opacity", 1.5)->find("[0, 1]"), std::string::npos);
    EXPECT_NE(template_param_problem(shape("tent"), "sigma", 1)->find("centre, width, opacity"), std::string::npos);
}

TEST(OpacityTemplate, ResolvesThroughTheOpacityFunction) {
    OpacityMapSettings map;
    map.source = OpacityTemplateSource{"window-level", {{"centre", 50}, {"width", 20}}};
    map.interpolation = OpacityInterpolation::linear;
    const OpacityFunction f(map, {0, 100});
    EXPECT_EQ(f(30), 0.0);
    EXPECT_DOUBLE_EQ(f(50), 0.5);
    EXPECT_EQ(f(90), 1.0);
}

TEST(OpacityPreset, EveryPresetIsValidAndStaysInRange) {
    for (const char* name : {"ct-skin", "ct-bone", "ct-skin-bone", "mri-brain", "sphere-shell", "marschner-lobb"})
        EXPECT_NE(find_opacity_preset(name), nullptr) << name;
    for (const OpacityPreset& p : opacity_presets()) {
        SCOPED_TRACE(p.name);
        ASSERT_GE(p.points.size(), 2u);
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            EXPECT_GE(p.points[i].alpha, 0.0);
            EXPECT_LE(p.points[i].alpha, 1.0);
            if (i > 0) { EXPECT_LT(p.points[i - 1].value, p.points[i].value); }
        }
        OpacityMapSettings map;
        map.source = OpacityPresetSource{p.name};
        const ValueRange range = p.normalised ? ValueRange{-3, 7} : ValueRange{0, 3272};
        const std::vector<OpacityPoint> resolved = resolved_points(map, range);
        ASSERT_EQ(resolved.size(), p.points.size());
        const double want_first = p.normalised ? from_unit(p.points.front().value, range) : p.points.front().value;
        EXPECT_DOUBLE_EQ(resolved.front().value, want_first);
        expect_in_unit_interval(resolved, range, p.name);
    }
}

}  // namespace
}  // namespace vs
