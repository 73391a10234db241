// Label overrides kept minimal: an item holds only the fields that differ from the table.
#include "label_edits.h"

#include <algorithm>
#include <utility>

#include <glm/common.hpp>

#include "core/labels/label_lookup.h"
#include "core/view/label_slice.h"

namespace vs::ui {
namespace {

// The table's own look of `value` (a label the table lacks looks as apply_label_items makes it).
LabelEntry table_look(const LabelTable& table, std::uint16_t value) {
    if (const LabelEntry* e = table.find(value)) return *e;
    return {value, "label " + std::to_string(value), generated_label_colour(value)};
}

// Sets one field of `value`'s item (made when missing, in ascending order), then drops the
// fields that equal the table's and an item left with none.
template <class Set>
bool edit_item(Scene& scene, const LabelTable& table, std::uint16_t value, Set set) {
    std::vector<LabelItem>& items = scene.labels.items;
    const std::vector<LabelItem> before = items;
    auto it = std::lower_bound(items.begin(), items.end(), value,
                               [](const LabelItem& item, std::uint16_t v) { return item.value < v; });
    if (it == items.end() || it->value != value) it = items.insert(it, LabelItem{value, {}, {}, {}, {}});
    set(*it);
    const LabelEntry own = table_look(table, value);
    if (it->name == own.name) it->name.reset();
    if (it->colour && glm::vec3(*it->colour) == own.colour) it->colour.reset();
    if (it->opacity && float(*it->opacity) == own.opacity) it->opacity.reset();
    if (it->visible == own.visible) it->visible.reset();
    if (!it->name && !it->colour && !it->opacity && !it->visible) items.erase(it);
    return items != before;
}

}  // namespace

bool set_label_visible(Scene& scene, const LabelTable& table, std::uint16_t value, bool visible) {
    return edit_item(scene, table, value, [&](LabelItem& item) { item.visible = visible; });
}

bool set_label_colour(Scene& scene, const LabelTable& table, std::uint16_t value, glm::dvec3 colour) {
    return edit_item(scene, table, value, [&](LabelItem& item) { item.colour = glm::clamp(colour, 0.0, 1.0); });
}

bool set_label_opacity(Scene& scene, const LabelTable& table, std::uint16_t value, double opacity) {
    return edit_item(scene, table, value, [&](LabelItem& item) { item.opacity = std::clamp(opacity, 0.0, 1.0); });
}

bool show_only_label(Scene& scene, const LabelTable& table, std::uint16_t value) {
    // The structure alone: the scan around it (its unlabelled voxels) goes too.
    bool changed = std::exchange(scene.labels.unlabelled, UnlabelledDisplay::hide) != UnlabelledDisplay::hide;
    for (const LabelEntry& e : table.entries())
        if (e.value != 0) changed |= set_label_visible(scene, table, e.value, e.value == value);
    return changed;
}

bool show_all_labels(Scene& scene, const LabelTable& table) {
    bool changed = std::exchange(scene.labels.unlabelled, UnlabelledDisplay::show) != UnlabelledDisplay::show;
    for (const LabelEntry& e : table.entries())
        if (e.value != 0) changed |= set_label_visible(scene, table, e.value, true);
    return changed;
}

bool contains_label(const std::vector<int>& labels, std::uint16_t value) {
    return std::find(labels.begin(), labels.end(), int(value)) != labels.end();
}

bool set_seed_label(Scene& scene, int seed, std::uint16_t value, bool on) {
    if (seed < 0 || seed >= int(scene.matte.seeds.size())) return false;
    int& label = scene.matte.seeds[std::size_t(seed)].label;
    const int next = on ? int(value) : (label == int(value) ? 0 : label);
    return std::exchange(label, next) != next;
}

namespace {

// Puts `value` in `list` (ascending) or takes it out; true on a change.
bool set_in(std::vector<int>& list, std::uint16_t value, bool on) {
    if (contains_label(list, value) == on) return false;
    if (on) list.insert(std::lower_bound(list.begin(), list.end(), int(value)), int(value));
    else list.erase(std::find(list.begin(), list.end(), int(value)));
    return true;
}

}  // namespace

bool set_cut_keeps_label(Scene& scene, std::uint16_t value, bool on) {
    const bool changed = set_in(scene.cut.keep_labels, value, on);
    return (on && set_in(scene.cut.remove_labels, value, false)) || changed;
}

bool set_cut_removes_label(Scene& scene, std::uint16_t value, bool on) {
    const bool changed = set_in(scene.cut.remove_labels, value, on);
    return (on && set_in(scene.cut.keep_labels, value, false)) || changed;
}

bool set_label_map(Scene& scene, const std::string& path) {
    LabelSettings& labels = scene.labels;
    if (labels.path == path && labels.table.empty()) return false;
    labels.path = path;
    labels.table.clear();
    labels.items.clear();
    for (Seed& seed : scene.matte.seeds) seed.label = 0;
    scene.cut.keep_labels.clear();
    scene.cut.remove_labels.clear();
    return true;
}

std::string label_probe_text(const SceneLabels* labels, const LabelTable& table, const Volume& scan, glm::dvec3 world) {
    if (!labels) return "";
    const std::optional<std::uint16_t> value = label_at(scan, labels->map, world);
    if (!value) return "";
    if (*value == 0) return "unlabelled";
    const LabelEntry* e = table.find(*value);
    return "label " + std::to_string(*value) + (e ? " " + e->name : "");
}

}  // namespace vs::ui
