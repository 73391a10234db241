// The opacity templates and their point generators.
#include "opacity_templates.h"

#include <algorithm>
#include <cmath>

namespace vs {
namespace {

// The next value above x that is still distinct after the map sorts and merges equal values:
// a degenerate shape (hi <= lo) becomes a step instead of losing a point.
double above(double x, double lo) {
    return std::max(x, lo + std::max(1e-9 * std::abs(lo), 1e-12));
}

std::vector<OpacityPoint> ramp(const TemplateParams& p) {
    const double lo = p.at("lo");
    return {{lo, 0.0}, {above(p.at("hi"), lo), p.at("opacity")}};
}

std::vector<OpacityPoint> window_level(const TemplateParams& p) {
    // As a CT viewer's grey window: transparent below centre - width/2, full above centre + width/2.
    const double c = p.at("centre"), half = 0.5 * p.at("width");
    return {{c - half, 0.0}, {above(c + half, c - half), p.at("opacity")}};
}

std::vector<OpacityPoint> tent(const TemplateParams& p) {
    const double c = p.at("centre"), half = 0.5 * p.at("width");
    return {{c - half, 0.0}, {c, p.at("opacity")}, {c + half, 0.0}};
}

std::vector<OpacityPoint> trapezoid(const TemplateParams& p) {
    const double lo = p.at("lo"), hi = above(p.at("hi"), lo), edge = p.at("edge"), a = p.at("opacity");
    return {{lo - edge, 0.0}, {lo, a}, {hi, a}, {hi + edge, 0.0}};
}

std::vector<OpacityPoint> gaussian(const TemplateParams& p) {
    // Half-sigma spacing keeps the monotone cubic within 1% of the bell; the outermost points
    // (4 sigma) are exactly 0 so the map is 0, not a faint haze, beyond them.
    const double c = p.at("centre"), s = p.at("sigma"), a = p.at("opacity");
    std::vector<OpacityPoint> points;
    for (int k = -8; k <= 8; ++k) {
        const double x = 0.5 * k;
        points.push_back({c + x * s, std::abs(k) == 8 ? 0.0 : a * std::exp(-0.5 * x * x)});
    }
    return points;
}

}  // namespace

const std::vector<OpacityTemplate>& opacity_templates() {
    using K = ParamKind;
    static const std::vector<OpacityTemplate> templates = {
        {"ramp", {{"lo", K::position, 0.25}, {"hi", K::position, 0.75}, {"opacity", K::opacity, 1.0}}, ramp},
        {"tent", {{"centre", K::position, 0.5}, {"width", K::width, 0.2}, {"opacity", K::opacity, 0.8}}, tent},
        {"trapezoid",
         {{"lo", K::position, 0.4}, {"hi", K::position, 0.6}, {"edge", K::width, 0.1}, {"opacity", K::opacity, 0.8}},
         trapezoid},
        {"gaussian", {{"centre", K::position, 0.5}, {"sigma", K::width, 0.05}, {"opacity", K::opacity, 0.8}}, gaussian},
        {"window-level",
         {{"centre", K::position, 0.5}, {"width", K::width, 0.5}, {"opacity", K::opacity, 1.0}}, window_level},
    };
    return templates;
}

const OpacityTemplate* find_opacity_template(std::string_view name) {
    for (const OpacityTemplate& t : opacity_templates())
        if (t.name == name) return &t;
    return nullptr;
}

std::string opacity_template_names() {
    std::string names;
    for (const OpacityTemplate& t : opacity_templates()) names += (names.empty() ? "" : ", ") + t.name;
    return names;
}

TemplateParams complete_params(const OpacityTemplate& t, const TemplateParams& given, ValueRange range) {
    TemplateParams out;
    for (const TemplateParam& p : t.params) {
        if (auto it = given.find(p.name); it != given.end()) {
            out[p.name] = it->second;
            continue;
        }
        const double span = double(range.span());
        // A constant volume has no span; a width of 0 would make every shape a step at one value.
        const double width_unit = span > 0 ? span : 1.0;
        switch (p.kind) {
            case ParamKind::position: out[p.name] = range.min + p.fallback * span; break;
            case ParamKind::width: out[p.name] = p.fallback * width_unit; break;
            case ParamKind::opacity: out[p.name] = p.fallback; break;
        }
    }
    return out;
}

std::vector<OpacityPoint> template_points(const OpacityTemplate& t, const TemplateParams& given,
                                          ValueRange range) {
    return t.generate(complete_params(t, given, range));
}

std::optional<std::string> template_param_problem(const OpacityTemplate& t, const std::string& name,
                                                  double value) {
    const auto it = std::find_if(t.params.begin(), t.params.end(),
                                 [&](const TemplateParam& p) { return p.name == name; });
    if (it == t.params.end()) {
        std::string known;
        for (const TemplateParam& p : t.params) known += (known.empty() ? "" : ", ") + p.name;
        return "\"" + name + "\" is not a parameter of \"" + t.name + "\" (known: " + known + ")";
    }
    if (!std::isfinite(value)) return "must be finite";
    if (it->kind == ParamKind::width && !(value > 0)) return "must be > 0";
    if (it->kind == ParamKind::opacity && !(value >= 0 && value <= 1)) return "must be in [0, 1]";
    return std::nullopt;
}

}  // namespace vs
