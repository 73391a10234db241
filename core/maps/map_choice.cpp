// Preset choice on open by modality and histogram.
#include "map_choice.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/volume/value_stats.h"

namespace vs {

const char* value_units_name(ValueUnits u) {
    switch (u) {
        case ValueUnits::hounsfield: return "Hounsfield units";
        case ValueUnits::ct_stored: return "CT numbers from 0 (uncalibrated)";
        case ValueUnits::relative: return "relative";
    }
    return "?";
}

std::optional<double> hounsfield_offset(ValueUnits u) {
    switch (u) {
        case ValueUnits::hounsfield: return 0.0;
        case ValueUnits::ct_stored: return 1024.0;
        case ValueUnits::relative: break;
    }
    return std::nullopt;
}

namespace {

bool integer_type(ScalarType t) { return t != ScalarType::f32 && t != ScalarType::f64; }

std::string format_value(double v) {
    std::ostringstream out;
    out << std::setprecision(4) << v;
    return out.str();
}

}  // namespace

namespace {

// The guess from modality and histogram, for files that state no unit.
ValueUnits guessed_units(const VolumeValues& v) {
    const ValueRange r = v.range;
    const bool ct = v.modality == "CT";
    if (ct && r.min < -500.0f) return ValueUnits::hounsfield;
    if (ct) return ValueUnits::ct_stored;
    if (!v.modality.empty()) return ValueUnits::relative;
    const auto bins = v.histogram();
    if (r.min <= -900.0f && r.max >= 300.0f && histogram_fraction(bins, r, -1100.0, -850.0) >= 0.01)
        return ValueUnits::hounsfield;
    if (integer_type(v.source_type) && r.min >= -50.0f && r.min <= 50.0f && r.max >= 1500.0f && r.max <= 4095.0f &&
        histogram_fraction(bins, r, r.min, r.min + 300.0) >= 0.2 &&
        histogram_fraction(bins, r, r.min + 900.0, r.min + 1200.0) >= 0.02)
        return ValueUnits::ct_stored;
    return ValueUnits::relative;
}

ValueUnits units_of(UnitsSetting s) {
    switch (s) {
        case UnitsSetting::hounsfield: return ValueUnits::hounsfield;
        case UnitsSetting::ct_stored: return ValueUnits::ct_stored;
        case UnitsSetting::relative:
        case UnitsSetting::automatic: break;
    }
    return ValueUnits::relative;
}

}  // namespace

VolumeValues volume_values(const Volume& v) {
    return {v.range(), v.modality(), v.source_type(), v.value_calibration(),
            [&v] { return v.histogram(kStatsBins); }};
}

UnitsDecision decide_value_units(const Volume& v, UnitsSetting setting) {
    return decide_value_units(volume_values(v), setting);
}

UnitsDecision decide_value_units(const VolumeValues& v, UnitsSetting setting) {
    const ValueCalibration& c = v.calibration;
    const std::string stated = c.statement.empty() ? "" : " (" + c.statement + ")";
    if (setting != UnitsSetting::automatic) {
        const ValueUnits u = units_of(setting);
        return {u, UnitsBasis::corrected, std::string(value_units_name(u)) + ", as set (volume.units)"};
    }
    switch (c.units) {
        case StatedUnits::hounsfield:
            return {ValueUnits::hounsfield, UnitsBasis::stated, "Hounsfield units, stated by the file" + stated};
        case StatedUnits::other:
            return {ValueUnits::relative, UnitsBasis::stated, "not Hounsfield units, stated by the file" + stated};
        case StatedUnits::rescaled: {
            // A rescale was applied: values that look like CT are then HU, never stored CT numbers.
            const ValueUnits u = guessed_units(v) == ValueUnits::relative ? ValueUnits::relative : ValueUnits::hounsfield;
            return {u, UnitsBasis::guessed,
                    std::string(value_units_name(u)) + ", guessed from the value range; the file states a rescale but no unit" + stated};
        }
        case StatedUnits::not_stated: break;
    }
    const ValueUnits u = guessed_units(v);
    return {u, UnitsBasis::guessed,
            std::string(value_units_name(u)) + ", guessed from the " + (v.modality.empty() ? "" : "modality and ") +
                "value range (the file states no unit)"};
}

ValueUnits value_units(const Volume& v, UnitsSetting setting) { return decide_value_units(v, setting).units; }

MapChoice choose_maps(const Volume& v, UnitsSetting setting) { return choose_maps(volume_values(v), setting); }

MapChoice choose_maps(const VolumeValues& v, UnitsSetting setting) {
    MapChoice c;
    const ValueUnits units = decide_value_units(v, setting).units;
    if (units != ValueUnits::relative) {
        const char* name = units == ValueUnits::hounsfield ? "ct-hu-skin-bone" : "ct-skin-bone";
        c.colour.source = ColourPresetSource{name};
        c.opacity.source = OpacityPresetSource{name};
        c.why = std::string("maps: ") + name + " (" + value_units_name(units) + ")";
        return c;
    }
    const ValueRange r = v.range;
    const auto bins = v.histogram();
    const double t = otsu_threshold(bins, r);
    const double top = std::max(histogram_percentile(bins, 0.99, r), t + 1e-6 * std::max(double(r.span()), 1.0));
    c.colour.source = ColourPresetSource{"mri-warm"};
    OpacityPoints points;
    for (const OpacityPoint p : {OpacityPoint{r.min, 0.0}, OpacityPoint{t, 0.0}, OpacityPoint{t + 0.25 * (top - t), 0.6},
                                 OpacityPoint{r.max, 0.6}})
        if (points.empty() || p.value > points.back().value) points.push_back(p);
    c.opacity.source = points;
    c.opacity.interpolation = OpacityInterpolation::linear;
    c.why = "maps: mri-warm, opacity from the histogram (object above " + format_value(t) + ")";
    return c;
}

}  // namespace vs
