// Plot axes and hit-testing for the map makers.
#include "map_edit.h"

#include <algorithm>

namespace vs {

double opacity_to_axis(double alpha, bool log_axis) {
    alpha = std::clamp(alpha, 0.0, 1.0);
    return log_axis ? std::log1p(kLogOpacityK * alpha) / std::log1p(kLogOpacityK) : alpha;
}

double axis_to_opacity(double f, bool log_axis) {
    f = std::clamp(f, 0.0, 1.0);
    return log_axis ? std::clamp(std::expm1(f * std::log1p(kLogOpacityK)) / kLogOpacityK, 0.0, 1.0) : f;
}

double PlotFrame::x_of(double value) const {
    const double span = double(range.span());
    const double t = span > 0 ? (value - range.min) / span : 0.5;
    return left + t * (right - left);
}

double PlotFrame::value_of(double x) const {
    const double t = right > left ? std::clamp((x - left) / (right - left), 0.0, 1.0) : 0.0;
    return range.min + t * double(range.span());
}

double PlotFrame::y_of(double alpha) const { return bottom - opacity_to_axis(alpha, log_opacity) * (bottom - top); }

double PlotFrame::alpha_of(double y) const {
    return bottom > top ? axis_to_opacity((bottom - y) / (bottom - top), log_opacity) : 0.0;
}

std::optional<std::size_t> hit_key(const std::vector<ColourKey>& keys, const PlotFrame& frame, double x,
                                   double tolerance) {
    std::optional<std::size_t> best;
    double best_d = tolerance;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const double d = std::abs(frame.x_of(keys[i].value) - x);
        if (d <= best_d) best = i, best_d = d;
    }
    return best;
}

std::optional<std::size_t> hit_point(const std::vector<OpacityPoint>& points, const PlotFrame& frame,
                                     double x, double y, double tolerance) {
    std::optional<std::size_t> best;
    double best_d = tolerance;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = std::hypot(frame.x_of(points[i].value) - x, frame.y_of(points[i].alpha) - y);
        if (d <= best_d) best = i, best_d = d;
    }
    return best;
}

std::vector<ColourKey> rescale_keys(std::vector<ColourKey> keys, ValueRange range) {
    if (keys.empty()) return keys;
    const auto [lo, hi] = std::minmax_element(keys.begin(), keys.end(),
                                              [](const ColourKey& a, const ColourKey& b) { return a.value < b.value; });
    const double from_min = lo->value, from_span = hi->value - lo->value;
    for (ColourKey& k : keys) {
        const double t = from_span > 0 ? (k.value - from_min) / from_span : 0.0;
        k.value = range.min + t * double(range.span());
    }
    return keys;
}

}  // namespace vs
