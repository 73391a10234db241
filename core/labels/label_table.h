// What each label value means and looks like: name, colour, opacity, visibility.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/labels/label_volume.h"

namespace vs {

struct LabelEntry {
    std::uint16_t value = 0;
    std::string name;
    glm::vec3 colour{1.0f};  // rgb in [0, 1]
    float opacity = 1.0f;    // [0, 1]
    bool visible = true;
    bool operator==(const LabelEntry&) const = default;
};

// Entries in ascending value, each value once (the readers refuse a table naming one twice).
class LabelTable {
public:
    LabelTable() = default;
    // Sorts `entries` by value; throws std::invalid_argument when a value appears twice.
    explicit LabelTable(std::vector<LabelEntry> entries);

    const std::vector<LabelEntry>& entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }
    // The entry for `value`, or nullptr.
    const LabelEntry* find(std::uint16_t value) const;

    // Sentences for the user about how the table was read or matched to a map.
    const std::vector<std::string>& notes() const { return notes_; }
    void add_note(std::string note) { notes_.push_back(std::move(note)); }

private:
    std::vector<LabelEntry> entries_;
    std::vector<std::string> notes_;
};

// A colour for a label no table names: hues a golden angle (137.5 degrees) apart for consecutive
// values, so neighbouring labels differ strongly and no two of the first hundreds coincide; the
// same value always gets the same colour.
glm::vec3 generated_label_colour(std::uint16_t value);

// `table` matched to `map`: every entry kept (a table naming labels the map does not hold is
// accepted, with a note saying how many), and an entry "label N" in a generated colour added for
// every label the map holds that the table does not name (with a note saying how many).
LabelTable complete_label_table(const LabelTable& table, const LabelVolume& map);

}  // namespace vs
