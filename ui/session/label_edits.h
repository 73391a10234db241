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
// Only `value` of the table's labels (not the background) stays visible.
bool show_only_label(Scene& scene, const LabelTable& table, std::uint16_t value);
// Every label of the table visible again (their colours and opacities stay).
bool show_all_labels(Scene& scene, const LabelTable& table);

// A newly chosen label map: labels.path set (the table: the file's own or the one beside it),
// the old map's overrides, label restrictions and cut labels dropped. False when it is open.
bool set_label_map(Scene& scene, const std::string& path);

// What the pointer is over in the slicer: "label 12 Precentral_L", "unlabelled", or "" when
// there is no label map or the point is off the grid. `table` has the scene's items applied.
std::string label_probe_text(const SceneLabels* labels, const LabelTable& table, const Volume& scan, glm::dvec3 world);

}  // namespace vs::ui
