// Built-in opacity maps for CT, MRI and the phantoms.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/maps/map_settings.h"

namespace vs {

struct OpacityPreset {
    std::string name;
    OpacityInterpolation interpolation;
    // As for colour presets: normalised points are stretched over the value range; the others
    // are data values (CT in CThead units 0..3272, phantoms in their own analytic units).
    bool normalised;
    std::vector<OpacityPoint> points;
};

const std::vector<OpacityPreset>& opacity_presets();
const OpacityPreset* find_opacity_preset(std::string_view name);  // nullptr when unknown
std::string opacity_preset_names();

}  // namespace vs
