// Built-in colour maps: the source of truth (assets/colour_maps/*.json are exported from these).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/maps/map_settings.h"

namespace vs {

struct ColourPreset {
    std::string name;
    ColourSpace space;
    // Normalised presets hold positions 0..1 that are stretched over the volume's value range;
    // the others hold data values (CT presets in the units of the CThead data, 0..3272), because
    // tissue classes sit at fixed CT numbers whatever the brightest voxel happens to be.
    bool normalised;
    std::vector<ColourKey> keys;
};

const std::vector<ColourPreset>& colour_presets();
// nullptr when no preset has that name.
const ColourPreset* find_colour_preset(std::string_view name);
// "a, b, c": for error messages that list what is known.
std::string colour_preset_names();

}  // namespace vs
