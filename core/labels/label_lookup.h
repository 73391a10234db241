// A scene's label settings resolved against the loaded table: per label value, whether it shows,
// its colour and its opacity scale, as the renderer and the slicer read them.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/labels/label_table.h"
#include "core/maps/label_settings.h"

namespace vs {

// The table with the scene's items (labels.items) laid over it: an item's fields replace the
// entry's; an item for a value the table lacks adds an entry ("label N", generated colour,
// unless the item says otherwise). The table's notes are kept.
LabelTable apply_label_items(const LabelTable& table, const LabelSettings& settings);

struct LabelLook {
    glm::vec3 colour{1.0f};  // rgb in [0, 1]; unused for label 0 and when the colour mode is off
    float opacity = 1.0f;    // scales the classified opacity: the label's opacity, 0 when hidden
    bool visible = true;
    bool operator==(const LabelLook&) const = default;
};

// One LabelLook per value 0..max (the largest value of the table or the items): a small, dense
// table to index by a voxel's label. Label 0 is the unlabelled voxels' look (labels.unlabelled).
class LabelLookup {
public:
    LabelLookup() = default;  // no label map: everything shows, and the colour mode is off
    LabelLookup(std::vector<LabelLook> looks, LabelColourMode mode) : looks_(std::move(looks)), mode_(mode) {}

    LabelColourMode colour_mode() const { return mode_; }
    // The look of `value`; a value beyond the table (no voxel of the loaded map holds one) shows
    // in its generated colour at full opacity.
    LabelLook look(std::uint16_t value) const {
        if (value < looks_.size()) return looks_[value];
        return {generated_label_colour(value), 1.0f, true};
    }
    std::span<const LabelLook> looks() const { return looks_; }
    bool operator==(const LabelLookup&) const = default;

private:
    std::vector<LabelLook> looks_;
    LabelColourMode mode_ = LabelColourMode::off;
};

// The lookup of `settings` (items, unlabelled, colour mode) over `table`, the label map's table
// as loaded (complete_label_table: every label the map holds has an entry). Values between the
// table's entries that no entry names get their generated colour.
LabelLookup resolve_label_lookup(const LabelSettings& settings, const LabelTable& table);

}  // namespace vs
