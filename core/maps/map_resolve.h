// Turns a map's source (explicit keys/points, a preset or a template) into data-unit keys/points.
#pragma once

#include <vector>

#include "core/maps/map_settings.h"
#include "core/volume/volume.h"

namespace vs {

// The keys the map stands for over `range`: a preset's keys placed onto the range (normalised
// presets stretched over it), otherwise the explicit or file keys as given. An unknown preset
// name (possible only for scenes built in code; parsing refuses it) gives no keys, the default
// ramp, so rendering never throws.
std::vector<ColourKey> resolved_keys(const ColourMapSettings& map, ValueRange range);
// Likewise for opacity: a template's points, a preset's, or the explicit points.
std::vector<OpacityPoint> resolved_points(const OpacityMapSettings& map, ValueRange range);

// Normalised position t in [0, 1] -> data value over `range`, and back (0 for an empty range).
double from_unit(double t, ValueRange range);
double to_unit(double value, ValueRange range);

}  // namespace vs
