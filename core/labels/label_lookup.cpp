// Laying a scene's label items over a table, and the dense per-value lookup made from the result.
#include "core/labels/label_lookup.h"

#include <algorithm>

namespace vs {

LabelTable apply_label_items(const LabelTable& table, const LabelSettings& settings) {
    std::vector<LabelEntry> entries = table.entries();
    for (const LabelItem& item : settings.items) {
        auto it = std::find_if(entries.begin(), entries.end(), [&](const LabelEntry& e) { return e.value == item.value; });
        if (it == entries.end()) {
            entries.push_back({item.value, "label " + std::to_string(item.value), generated_label_colour(item.value)});
            it = entries.end() - 1;
        }
        if (item.name) it->name = *item.name;
        if (item.colour) it->colour = glm::vec3(*item.colour);
        if (item.opacity) it->opacity = float(*item.opacity);
        if (item.visible) it->visible = *item.visible;
    }
    LabelTable applied(std::move(entries));
    for (const std::string& note : table.notes()) applied.add_note(note);
    return applied;
}

LabelLookup resolve_label_lookup(const LabelSettings& settings, const LabelTable& table) {
    const LabelTable applied = apply_label_items(table, settings);
    const std::size_t size = applied.size() == 0 ? 1 : std::size_t(applied.entries().back().value) + 1;
    std::vector<LabelLook> looks(size);
    for (std::size_t v = 1; v < size; ++v) looks[v].colour = generated_label_colour(std::uint16_t(v));
    for (const LabelEntry& e : applied.entries())
        looks[e.value] = {e.colour, e.visible ? e.opacity : 0.0f, e.visible};
    // The background is never coloured by a label; only labels.unlabelled decides whether it shows.
    const bool unlabelled = settings.unlabelled == UnlabelledDisplay::show;
    looks[0] = {glm::vec3(1.0f), unlabelled ? 1.0f : 0.0f, unlabelled};
    return LabelLookup(std::move(looks), settings.colour_mode);
}

}  // namespace vs
