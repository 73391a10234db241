// The vocabulary of colour and opacity maps as a scene states them: keys, points and their sources.
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

namespace vs {

enum class ColourSpace { rgb, oklab };

// What the user says the values measure (scene key volume.units), over what the file states or
// the range suggests (core/maps/map_choice.h): automatic believes the file, then the guess.
enum class UnitsSetting { automatic, hounsfield, ct_stored, relative };

struct ColourKey {
    double value;
    glm::dvec3 rgb;
    bool operator==(const ColourKey&) const = default;
};

using ColourKeys = std::vector<ColourKey>;  // explicit keys; empty: a grey ramp over the value range
// A built-in preset (core/maps/colour_presets.h), placed onto the volume's value range when the
// map is evaluated, since only then is it known.
struct ColourPresetSource {
    std::string name;
    bool operator==(const ColourPresetSource&) const = default;
};
// A ParaView colour-map file and the keys read from it; saving writes the reference.
struct ColourFileSource {
    std::string path;
    ColourKeys keys;
    bool operator==(const ColourFileSource&) const = default;
};
// Where a colour map's keys come from: exactly one source.
using ColourMapSource = std::variant<ColourKeys, ColourPresetSource, ColourFileSource>;

struct ColourMapSettings {
    ColourMapSource source;
    ColourSpace space = ColourSpace::rgb;

    // The keys the map holds (explicit, or read from a file); null for a preset.
    const ColourKeys* keys() const;
    // Makes explicit keys the source (the current ones if it is already) and returns them.
    ColourKeys& explicit_keys();
    bool operator==(const ColourMapSettings&) const = default;
};

enum class OpacityInterpolation { linear, monotone_cubic };

struct OpacityPoint {
    double value;
    double alpha;
    bool operator==(const OpacityPoint&) const = default;
};

using OpacityPoints = std::vector<OpacityPoint>;  // explicit points; empty: a linear ramp 0..1
// A built-in preset (core/maps/opacity_presets.h), resolved against the value range when evaluated.
struct OpacityPresetSource {
    std::string name;
    bool operator==(const OpacityPresetSource&) const = default;
};
// A template (core/maps/opacity_templates.h) with its parameters in data units; missing ones
// default from the value range when the map is evaluated.
struct OpacityTemplateSource {
    std::string name;
    std::map<std::string, double> params;
    bool operator==(const OpacityTemplateSource&) const = default;
};
// Where an opacity map's points come from: exactly one source.
using OpacityMapSource = std::variant<OpacityPoints, OpacityPresetSource, OpacityTemplateSource>;

struct OpacityMapSettings {
    OpacityMapSource source;
    OpacityInterpolation interpolation = OpacityInterpolation::monotone_cubic;

    const OpacityPoints* points() const;  // the explicit points; null for a preset or template
    OpacityPoints& explicit_points();     // makes explicit points the source and returns them
    bool operator==(const OpacityMapSettings&) const = default;
};

inline const ColourKeys* ColourMapSettings::keys() const {
    if (const auto* file = std::get_if<ColourFileSource>(&source)) return &file->keys;
    return std::get_if<ColourKeys>(&source);
}
inline ColourKeys& ColourMapSettings::explicit_keys() {
    if (!std::holds_alternative<ColourKeys>(source)) source = ColourKeys{};
    return std::get<ColourKeys>(source);
}
inline const OpacityPoints* OpacityMapSettings::points() const { return std::get_if<OpacityPoints>(&source); }
inline OpacityPoints& OpacityMapSettings::explicit_points() {
    if (!std::holds_alternative<OpacityPoints>(source)) source = OpacityPoints{};
    return std::get<OpacityPoints>(source);
}

}  // namespace vs
