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

namespace {

// A preset's keys or points onto the range: normalised ones are stretched over it.
template <class T>
std::vector<T> placed(std::vector<T> items, bool normalised, ValueRange range) {
    if (normalised)
        for (T& item : items) item.value = from_unit(item.value, range);
    return items;
}

}  // namespace

std::vector<ColourKey> resolved_keys(const ColourMapSettings& map, ValueRange range) {
    if (const auto* named = std::get_if<ColourPresetSource>(&map.source)) {
        const ColourPreset* preset = find_colour_preset(named->name);
        return preset ? placed(preset->keys, preset->normalised, range) : std::vector<ColourKey>{};
    }
    return *map.keys();
}

std::vector<OpacityPoint> resolved_points(const OpacityMapSettings& map, ValueRange range) {
    if (const auto* shape = std::get_if<OpacityTemplateSource>(&map.source)) {
        const OpacityTemplate* t = find_opacity_template(shape->name);
        return t ? template_points(*t, shape->params, range) : std::vector<OpacityPoint>{};
    }
    if (const auto* named = std::get_if<OpacityPresetSource>(&map.source)) {
        const OpacityPreset* preset = find_opacity_preset(named->name);
        return preset ? placed(preset->points, preset->normalised, range) : std::vector<OpacityPoint>{};
    }
    return *map.points();
}

}  // namespace vs
