// The precision of data values in the map makers.
#include "value_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vs::ui {

double ValueFormat::round(double value) const { return std::round(value / step) * step; }

std::string ValueFormat::text(double value) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    return buf;
}

bool integer_valued(const Volume& v) {
    if (v.voxels().type() != StorageType::f32) return true;
    const ScalarType t = v.source_type();
    const bool integer_type = t != ScalarType::f32 && t != ScalarType::f64;
    const ValueRange r = v.range();
    return integer_type && std::floor(r.min) == r.min && std::floor(r.max) == r.max;
}

ValueFormat value_format(ValueRange range, bool integers) {
    ValueFormat f;
    const double span = double(range.span());
    // Four significant digits of the range: 0..2400 in whole units, 0..1 in thousandths.
    const int magnitude = span > 0.0 && std::isfinite(span) ? int(std::floor(std::log10(span))) : 0;
    f.decimals = std::clamp(3 - magnitude, 0, 9);
    if (integers) f.decimals = 0;
    f.step = std::pow(10.0, -f.decimals);
    f.min_gap = std::max(1.0, std::ceil(kMinGapFraction * span / f.step)) * f.step;
    f.printf = "%." + std::to_string(f.decimals) + "f";
    return f;
}

}  // namespace vs::ui
