// Every label edit the Labels pane and the slicer make: each one an override in the scene's
// labels.items, so it is undone, redone and saved as any scene edit is. No ImGui or GL here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "core/labels/label_table.h"
#include "core/scene/scene.h"
#include "core/scene_file/scene_labels.h"

namespace vs::ui {

// Each returns true when the scene changed. `table` is the loaded map's table (SceneLabels::table),
// whose look an override departs from; an item that no longer departs from it is dropped, so
// the scene says only what the user changed.
bool set_label_visible(Scene& scene, const LabelTable& table, std::uint16_t value, bool visible);
bool set_label_colour(Scene& scene, const LabelTable& table, std::uint16_t value, glm::dvec3 colour);
bool set_label_opacity(Scene& scene, const LabelTable& table, std::uint16_t value, double opacity);
// Only `value` of the table's labels stays visible, and the unlabelled voxels are hidden: the
// structure alone.
bool show_only_label(Scene& scene, const LabelTable& table, std::uint16_t value);
// Every label of the table, and the unlabelled voxels, visible again (their colours and
// opacities stay).
bool show_all_labels(Scene& scene, const LabelTable& table);

// Restrictions to one label: seed `seed` acts only on `value` (or, with `on` false, on any
// voxel again); the cut never cuts `value` (cut.keep_labels) or cuts only the listed labels
// (cut.remove_labels). A label is kept or cut-only, never both: adding it to one list takes it
// off the other. False when nothing changed (or `seed` is no seed).
bool set_seed_label(Scene& scene, int seed, std::uint16_t value, bool on);
bool set_cut_keeps_label(Scene& scene, std::uint16_t value, bool on);
bool set_cut_removes_label(Scene& scene, std::uint16_t value, bool on);
bool contains_label(const std::vector<int>& labels, std::uint16_t value);

// A newly chosen label map: labels.path set (the table: the file's own or the one beside it),
// the old map's overrides, label restrictions and cut labels dropped. False when it is open.
bool set_label_map(Scene& scene, const std::string& path);

// What the pointer is over in the slicer: "label 12 Precentral_L", "unlabelled", or "" when
// there is no label map or the point is off the grid. `table` has the scene's items applied.
std::string label_probe_text(const SceneLabels* labels, const LabelTable& table, const Volume& scan, glm::dvec3 world);

}  // namespace vs::ui
