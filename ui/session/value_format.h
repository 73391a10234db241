// How the map makers show, round and space data values: the precision the volume's values call
// for (integers for integer data, about four significant digits of the range otherwise). No ImGui.
#pragma once

#include <string>

#include "core/volume/volume.h"

namespace vs::ui {

// The map makers keep keys and points at least this fraction of the value range apart, so two
// never coincide (and both stay where the mouse can take each).
inline constexpr double kMinGapFraction = 0.002;

struct ValueFormat {
    int decimals = 0;       // digits after the point
    double step = 1.0;      // 10^-decimals: what the mouse's values are rounded to
    double min_gap = 1.0;   // kMinGapFraction of the range, rounded up to whole steps
    std::string printf = "%.0f";  // for ImGui's fields

    double round(double value) const;
    std::string text(double value) const;
};

// Whether every value of the volume is an integer: kept at an integer width, or read from an
// integer type without a rescale that made the range fractional.
bool integer_valued(const Volume& volume);

// The format for values in `range`; `integers` forces whole steps.
ValueFormat value_format(ValueRange range, bool integers);
inline ValueFormat value_format(const Volume& v) { return value_format(v.range(), integer_valued(v)); }

}  // namespace vs::ui
