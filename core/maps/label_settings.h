// The vocabulary of label maps as a scene states them: which files, and how each label looks.
// A description only: the label volume and table are loaded beside the scene (core/scene_file).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vs {

// Whether voxels no label claims (label 0, the background) are drawn as the maps say or hidden.
enum class UnlabelledDisplay { show, hide };
// How a label's colour meets the colour map's: replaces it, tints it (multiplies), or is not
// used (the labels then only hide and scale opacity).
enum class LabelColourMode { replace, tint, off };
// How the slicer draws labels over the slice: their outlines, translucent fills, or not at all.
enum class SlicerLabelStyle { outline, fill, off };

// One label's overrides of the table; a field left empty keeps the table's (or the generated) look.
struct LabelItem {
    std::uint16_t value = 0;
    std::optional<std::string> name;
    std::optional<glm::dvec3> colour;  // rgb in [0, 1]
    std::optional<double> opacity;     // [0, 1]: scales the classified opacity of the label's voxels
    std::optional<bool> visible;
    bool operator==(const LabelItem&) const = default;
};

struct LabelSettings {
    std::string path;   // the label volume; resolved against the scene's folder; empty: no labels
    std::string table;  // names and colours; empty: the label file's own (.seg.nrrd), MRIcron's
                        // .lut / .txt beside it, else generated colours
    std::vector<LabelItem> items;  // ascending value, each value once
    UnlabelledDisplay unlabelled = UnlabelledDisplay::show;
    LabelColourMode colour_mode = LabelColourMode::replace;
    SlicerLabelStyle slicer_style = SlicerLabelStyle::outline;
    double slicer_opacity = 0.6;  // of the slicer's outlines or fills
    bool operator==(const LabelSettings&) const = default;
};

// The item for `value`, or nullptr.
inline const LabelItem* find_label_item(const LabelSettings& labels, std::uint16_t value) {
    for (const LabelItem& item : labels.items)
        if (item.value == value) return &item;
    return nullptr;
}

}  // namespace vs
