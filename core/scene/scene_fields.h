// The table of the scene file's keys: the reader, writer, range checks and README list derive from it.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/scene/scene.h"

namespace vs {

// What the renderer must redo when a field changes (core/README.md, Sample cache): a fresh
// render that samples again, a re-composite of the cached samples, an overlay of the pixels a
// seed touches, or nothing. It mirrors what the renderer's cache keys hold.
enum class Invalidates { samples, composite, seeds, none };
const char* invalidates_name(Invalidates what);

// A plain field: where it lives in a Scene. One accessor serves reading and writing.
template <class T>
struct Member {
    T& (*at)(Scene&);
    const T& get(const Scene& s) const { return at(const_cast<Scene&>(s)); }  // `at` only reads here
};
// A file path, resolved against the scene file's folder when read.
struct PathMember {
    std::string& (*at)(Scene&);
    const std::string& get(const Scene& s) const { return at(const_cast<Scene&>(s)); }
};
// A field whose reading and writing involve other fields (a map's source, the seeds, the format
// tag), handled by hand in core/scene_file; `type` says what the file holds there.
struct Composite {
    const char* type;
};

using FieldAccess =
    std::variant<Member<bool>, Member<int>, Member<double>, Member<std::string>, Member<glm::dvec3>,
                 Member<std::optional<double>>, Member<std::optional<glm::dvec3>>, Member<std::optional<glm::ivec3>>,
                 Member<std::optional<std::array<double, 2>>>, Member<Projection>, Member<GradientMethod>,
                 Member<GradientStorage>, Member<ColourSpace>, Member<OpacityInterpolation>, Member<CutFacing>,
                 Member<UnitsSetting>, Member<UnlabelledDisplay>, Member<LabelColourMode>, Member<SlicerLabelStyle>,
                 Member<std::vector<int>>, PathMember, Composite>;

// The values a number may take. A violation reads "scene key "K": must be ...", generated from
// the bounds unless `phrase` says it otherwise; `show_value` adds ", got V" (and states a closed
// range as "between A and B"); `reported_as` names the key of a check shared by several fields.
struct Range {
    double min = -kInf, max = kInf;
    bool min_open = false, max_open = false;
    std::vector<double> one_of;  // allowed values instead of bounds
    const char* phrase = nullptr;
    bool show_value = false;
    const char* reported_as = nullptr;

    bool limits() const { return !one_of.empty() || min > -kInf || max < kInf; }
    bool admits(double v) const;
    std::string text() const;     // "[0, 1)", "> 0", "8 or 16"
    std::string problem() const;  // "must be in [0, 1)"
};

struct SceneField {
    const char* key;  // "lighting.depth_cue.k"
    FieldAccess access;
    Invalidates invalidates;
    const char* doc;
    // Another valid value (JSON text) that tests/scene_file sets to check `invalidates`; null
    // where the file admits only one value.
    const char* example;
    Range range = {};
};

// Every key of the scene file, in the order the file is read and checked.
std::span<const SceneField> scene_fields();
const SceneField* find_scene_field(const std::string& key);
// What the file holds at the key: "number", "[x, y, z] or null", "orthographic | perspective".
std::string field_type_text(const SceneField& field);
// The keys directly below a section ("" is the top level), in table order: "lighting" gives
// ka, kd, ks, m, light_dir, two_sided, depth_cue.
std::vector<std::string> scene_section_children(const std::string& section);

// The scene file's names of an enum's values, in declaration order.
template <class E>
using EnumNames = std::span<const std::pair<const char*, E>>;
EnumNames<Projection> enum_names(Projection);
EnumNames<GradientMethod> enum_names(GradientMethod);
EnumNames<GradientStorage> enum_names(GradientStorage);
EnumNames<ColourSpace> enum_names(ColourSpace);
EnumNames<OpacityInterpolation> enum_names(OpacityInterpolation);
EnumNames<CutFacing> enum_names(CutFacing);
EnumNames<UnitsSetting> enum_names(UnitsSetting);
EnumNames<UnlabelledDisplay> enum_names(UnlabelledDisplay);
EnumNames<LabelColourMode> enum_names(LabelColourMode);
EnumNames<SlicerLabelStyle> enum_names(SlicerLabelStyle);

// Label values as a scene states them: integers 0..65535 (0: unlabelled).
inline constexpr int kMaxLabelValue = 65535;

template <class E>
const char* name_of(E value) {
    for (const auto& [name, v] : enum_names(E{}))
        if (v == value) return name;
    return "?";
}

}  // namespace vs
