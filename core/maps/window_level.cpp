// Window/level mapping and defaults.
#include "window_level.h"

#include <algorithm>

#include "core/maps/map_choice.h"
#include "core/volume/value_stats.h"

namespace vs {

double window_grey(double value, WindowLevel w) {
    const double width = std::max(w.width, 1e-12);
    return std::clamp((value - (w.level - 0.5 * width)) / width, 0.0, 1.0);
}

const std::vector<WindowPreset>& ct_window_presets() {
    static const std::vector<WindowPreset> presets = {
        {"brain", {40, 80}}, {"soft tissue", {50, 350}}, {"bone", {400, 1800}}, {"lung", {-600, 1500}}};
    return presets;
}

WindowLevel percentile_window(const Volume& volume, double lo, double hi) {
    const auto bins = volume.histogram(kStatsBins);
    const double a = histogram_percentile(bins, lo, volume.range());
    double b = histogram_percentile(bins, hi, volume.range());
    if (b <= a) b = std::max(double(volume.range().max), a + 1e-6);  // constant data: still a valid window
    return {0.5 * (a + b), b - a};
}

WindowLevel default_window(const Volume& volume, UnitsSetting units) {
    if (value_units(volume, units) == ValueUnits::hounsfield) return ct_window_presets()[1].window;
    return percentile_window(volume);
}

WindowLevel drag_window(WindowLevel w, double dx, double dy, int h, ValueRange range) {
    const double per_pixel = std::max(double(range.span()), 1e-6) / std::max(h, 1);
    w.width = std::max(w.width + dx * per_pixel, per_pixel);
    w.level += dy * per_pixel;
    return w;
}

}  // namespace vs
