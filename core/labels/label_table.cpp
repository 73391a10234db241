// LabelTable, the generated colours and the table matched to a map.
#include "core/labels/label_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vs {

LabelTable::LabelTable(std::vector<LabelEntry> entries) : entries_(std::move(entries)) {
    std::stable_sort(entries_.begin(), entries_.end(),
                     [](const LabelEntry& a, const LabelEntry& b) { return a.value < b.value; });
    for (std::size_t n = 1; n < entries_.size(); ++n)
        if (entries_[n].value == entries_[n - 1].value)
            throw std::invalid_argument("label " + std::to_string(entries_[n].value) + " is named twice");
}

const LabelEntry* LabelTable::find(std::uint16_t value) const {
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), value,
                                     [](const LabelEntry& e, std::uint16_t v) { return e.value < v; });
    return it != entries_.end() && it->value == value ? &*it : nullptr;
}

glm::vec3 generated_label_colour(std::uint16_t value) {
    // The golden angle as a fraction of the hue circle: 1 - 1/phi.
    constexpr double kGoldenTurn = 0.38196601125010515;
    const double hue = std::fmod(double(value) * kGoldenTurn, 1.0) * 6.0;
    // HSV with saturation 0.7 and value 0.95: vivid but not glaring beside a grey scan.
    constexpr double kValue = 0.95, kSaturation = 0.7;
    const double chroma = kValue * kSaturation, low = kValue - chroma;
    const double x = chroma * (1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0));
    glm::dvec3 rgb;
    switch (int(hue) % 6) {
        case 0: rgb = {chroma, x, 0.0}; break;
        case 1: rgb = {x, chroma, 0.0}; break;
        case 2: rgb = {0.0, chroma, x}; break;
        case 3: rgb = {0.0, x, chroma}; break;
        case 4: rgb = {x, 0.0, chroma}; break;
        default: rgb = {chroma, 0.0, x}; break;
    }
    return glm::vec3(rgb + low);
}

LabelTable complete_label_table(const LabelTable& table, const LabelVolume& map) {
    std::vector<LabelEntry> entries = table.entries();
    std::size_t absent = 0, unnamed = 0;
    for (const LabelEntry& e : table.entries())
        if (e.value != 0 && !std::binary_search(map.present().begin(), map.present().end(), e.value)) ++absent;
    for (const std::uint16_t value : map.present()) {
        if (table.find(value)) continue;
        entries.push_back({value, "label " + std::to_string(value), generated_label_colour(value), 1.0f, true});
        ++unnamed;
    }
    LabelTable complete(std::move(entries));
    for (const std::string& note : table.notes()) complete.add_note(note);
    if (absent > 0)
        complete.add_note("The table names " + std::to_string(absent) + " label" + (absent == 1 ? "" : "s") +
                          " that " + map.name() + " does not hold.");
    if (unnamed > 0)
        complete.add_note(std::to_string(unnamed) + " label" + (unnamed == 1 ? "" : "s") + " of " + map.name() +
                          (unnamed == 1 ? " has" : " have") + " no entry in the table and got generated colours.");
    return complete;
}

}  // namespace vs
