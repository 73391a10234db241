// Colour and opacity maps on their own, in ParaView's preset JSON: a list of objects (or one
// object) with "Name", "ColorSpace", "RGBPoints": [x, r, g, b, ...] and, for opacity,
// "Points": [x, alpha, midpoint, sharpness, ...].
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/maps/map_settings.h"

namespace vs {

// A map file that cannot be used; the message names the file and the problem.
class MapFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct NamedColourMap {
    std::string name;
    ColourSpace space = ColourSpace::rgb;
    std::vector<ColourKey> keys;  // as written in the file (data units, or 0..1 for generic presets)
};

struct NamedOpacityMap {
    std::string name;
    OpacityInterpolation interpolation = OpacityInterpolation::linear;
    std::vector<OpacityPoint> points;
};

// "RGB" reads as rgb; "Lab", "Diverging" and "Lab/CIEDE2000" as oklab, the perceptual space we
// have; "HSV" and "Step" are refused, since interpolating them in RGB would change the map.
// `source` names the file in error messages. The first map of a list is used.
NamedColourMap parse_paraview_colour_map(const nlohmann::json& j, const std::string& source);
NamedColourMap read_paraview_colour_map(const std::string& path);
// Writes [{"Name", "ColorSpace" ("RGB" or, for oklab, "Lab"), "RGBPoints"}], atomically.
nlohmann::json paraview_colour_map_json(const NamedColourMap& map);
void write_paraview_colour_map(const NamedColourMap& map, const std::string& path);

// Opacity: ParaView's "Points" with midpoint 0.5 and sharpness 0 (ParaView's linear segments);
// other midpoints and sharpnesses are refused, as we cannot draw them. Our monotone-cubic
// interpolation is kept in an extra "Interpolation" key, which ParaView ignores.
NamedOpacityMap parse_paraview_opacity_map(const nlohmann::json& j, const std::string& source);
NamedOpacityMap read_paraview_opacity_map(const std::string& path);
nlohmann::json paraview_opacity_map_json(const NamedOpacityMap& map);
void write_paraview_opacity_map(const NamedOpacityMap& map, const std::string& path);

}  // namespace vs
