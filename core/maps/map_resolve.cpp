// Resolution of presets and templates against the volume's value range.
#include "map_resolve.h"

#include "core/maps/colour_presets.h"
#include "core/maps/opacity_presets.h"
#include "core/maps/opacity_templates.h"

namespace vs {

double from_unit(double t, ValueRange range) { return range.min + t * double(range.span()); }

double to_unit(double value, ValueRange range) {
    return range.span() > 0 ? (value - range.min) / double(range.span()) : 0.0;
}

std::vector<ColourKey> resolved_keys(const ColourMapSettings& map, ValueRange range) {
    const ColourPreset* preset = map.preset.empty() ? nullptr : find_colour_preset(map.preset);
    if (!preset) return map.keys;
    std::vector<ColourKey> keys = preset->keys;
    if (preset->normalised)
        for (ColourKey& k : keys) k.value = from_unit(k.value, range);
    return keys;
}

std::vector<OpacityPoint> resolved_points(const OpacityMapSettings& map, ValueRange range) {
    if (!map.template_name.empty())
        if (const OpacityTemplate* t = find_opacity_template(map.template_name))
            return template_points(*t, map.template_params, range);
    const OpacityPreset* preset = map.preset.empty() ? nullptr : find_opacity_preset(map.preset);
    if (!preset) return map.points;
    std::vector<OpacityPoint> points = preset->points;
    if (preset->normalised)
        for (OpacityPoint& p : points) p.value = from_unit(p.value, range);
    return points;
}

}  // namespace vs
