// The editing logic of the colour and opacity map makers, free of ImGui so tests can drive it:
// plot axes (with the log opacity axis), hit-testing, inserting, moving and deleting keys.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "core/maps/map_settings.h"
#include "core/volume/volume.h"

namespace vs {

// The log opacity axis is log(1 + K a) / log(1 + K): 0 and 1 stay at the ends while the first
// thousandth of opacity takes a tenth of the height, where thin or translucent tissue lives.
inline constexpr double kLogOpacityK = 1000.0;
double opacity_to_axis(double alpha, bool log_axis);  // alpha in [0,1] -> height fraction in [0,1]
double axis_to_opacity(double f, bool log_axis);      // the inverse, clamped to [0,1]

// A plot rectangle in pixels (y grows downwards) over the value range and opacities 0..1.
struct PlotFrame {
    ValueRange range;
    double left = 0, right = 1, top = 0, bottom = 1;
    bool log_opacity = false;

    double x_of(double value) const;
    double value_of(double x) const;  // clamped into the range
    double y_of(double alpha) const;
    double alpha_of(double y) const;  // clamped into [0, 1]
};

// The key whose marker (at x_of(value)) is nearest to pixel x, if within `tolerance` pixels.
std::optional<std::size_t> hit_key(const std::vector<ColourKey>& keys, const PlotFrame& frame, double x,
                                   double tolerance);
// The point nearest to pixel (x, y), if within `tolerance` pixels.
std::optional<std::size_t> hit_point(const std::vector<OpacityPoint>& points, const PlotFrame& frame,
                                     double x, double y, double tolerance);

// Keys (ColourKey) and points (OpacityPoint) are kept sorted by value with distinct values, the
// form ColourFunction::keys() and OpacityFunction::points() hand out.

// Inserts keeping the order and returns the new item's index; an item at an existing value is
// nudged just above it, because equal values merge when the map is evaluated.
template <class T>
std::size_t insert_sorted(std::vector<T>& items, T item) {
    std::size_t i = 0;
    while (i < items.size() && items[i].value <= item.value) ++i;
    if (i > 0 && items[i - 1].value == item.value)
        item.value = std::nextafter(item.value, std::numeric_limits<double>::infinity());
    items.insert(items.begin() + std::ptrdiff_t(i), item);
    return i;
}

// Moves item i to `value`, clamped between its neighbours at least `min_gap` from each (the
// smallest double step when 0), so the order and the item both survive and no two items
// coincide, and into `range` where the neighbours leave it free. Neighbours closer than two
// gaps leave it half way between them.
template <class T>
void move_to(std::vector<T>& items, std::size_t i, double value, ValueRange range, double min_gap = 0.0) {
    const double inf = std::numeric_limits<double>::infinity();
    const bool has_prev = i > 0, has_next = i + 1 < items.size();
    double lo = !has_prev ? double(range.min)
                          : (min_gap > 0.0 ? items[i - 1].value + min_gap : std::nextafter(items[i - 1].value, inf));
    double hi = !has_next ? double(range.max)
                          : (min_gap > 0.0 ? items[i + 1].value - min_gap : std::nextafter(items[i + 1].value, -inf));
    if (has_prev && has_next && lo > hi) lo = hi = 0.5 * (items[i - 1].value + items[i + 1].value);
    items[i].value = value < lo ? lo : (value > hi ? hi : value);
    // A neighbour outside the range leaves lo > hi; then the neighbour bound wins.
    if (has_prev && !(items[i].value > items[i - 1].value)) items[i].value = lo;
    if (has_next && !(items[i].value < items[i + 1].value)) items[i].value = hi;
}

// Deletes item i unless it is the last one left (an empty map silently means a default ramp,
// which is not what deleting one key should do). Returns whether it deleted.
template <class T>
bool erase_keeping_one(std::vector<T>& items, std::size_t i) {
    if (items.size() <= 1 || i >= items.size()) return false;
    items.erase(items.begin() + std::ptrdiff_t(i));
    return true;
}

// Stretches the keys' own span onto `range` (ParaView's "rescale to data range"), e.g. after
// importing a map saved in normalised positions. A single key moves to the range's minimum.
std::vector<ColourKey> rescale_keys(std::vector<ColourKey> keys, ValueRange range);

}  // namespace vs
