// Parametric opacity shapes (ramp, tent, trapezoid, Gaussian, window/level) that generate points.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/maps/map_settings.h"
#include "core/volume/volume.h"

namespace vs {

enum class ParamKind {
    position,  // a data value; defaults to a fraction of the way through the value range
    width,     // a data-value distance > 0; defaults to a fraction of the range's span
    opacity,   // in [0, 1]; defaults to the given value
};

struct TemplateParam {
    std::string name;
    ParamKind kind;
    double fallback;  // fraction of the range (position, width) or the value itself (opacity)
};

using TemplateParams = std::map<std::string, double>;

struct OpacityTemplate {
    std::string name;
    std::vector<TemplateParam> params;
    std::vector<OpacityPoint> (*generate)(const TemplateParams& complete);
};

const std::vector<OpacityTemplate>& opacity_templates();
const OpacityTemplate* find_opacity_template(std::string_view name);  // nullptr when unknown
std::string opacity_template_names();

// Every parameter of `t`: the given ones, the rest at their defaults over `range`.
TemplateParams complete_params(const OpacityTemplate& t, const TemplateParams& given, ValueRange range);
// The points of `t` with `given` completed over `range`.
std::vector<OpacityPoint> template_points(const OpacityTemplate& t, const TemplateParams& given,
                                          ValueRange range);
// Why `value` is not acceptable for parameter `name` of `t`, or nothing when it is.
std::optional<std::string> template_param_problem(const OpacityTemplate& t, const std::string& name,
                                                  double value);

}  // namespace vs
