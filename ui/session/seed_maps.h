// Seeds with their own maps in the explorer: planting a seed with its focus maps, turning a
// seed's own maps on and off, and whose maps the Maps panel edits (docs/explorer.md, "A seed's
// own maps"). No ImGui or GL here.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "core/volume/volume.h"
#include "voxel_source.h"
#include "ui/session/seed_edits.h"

namespace vs::ui {

// True when the seed has an opacity or a colour map of its own.
bool has_own_maps(const Seed& seed);

// Gives seed i its default focus maps (core/seeds/focus_maps.h): an opacity band around the
// value under it and its palette colour. Reads a few hundred voxels whatever the volume's size.
// False (nothing changes) when i is out of range.
bool give_focus_maps(Scene& scene, const Volume& volume, int i);
// The same with the maps `voxels` gives (a render server gives none yet: then false, and
// nothing changes).
bool give_focus_maps(Scene& scene, VoxelSource& voxels, const Volume& volume, int i);

// Seed i uses the global maps again (its own are dropped); false when it had none or i is out
// of range.
bool use_global_maps(Scene& scene, int i);

// A click's new seed at p: the first seed's matte defaults (ui/session/first_seed.h), the seed
// added and selected (ui/session/seed_edits.h), its focus maps, and the Maps panel set to edit them.
void plant_focused_seed(Scene& scene, const Volume& volume, SeedTool& tool, glm::dvec3 p);
// The same with the focus maps `voxels` gives; returns false when it gave none (the seed is
// planted with the global maps).
bool plant_focused_seed(Scene& scene, VoxelSource& voxels, const Volume& volume, SeedTool& tool, glm::dvec3 p);

// The seed whose maps the Maps panel edits: the tool's choice while that seed exists and has maps
// of its own, else -1 (the global maps).
int maps_target(const Scene& scene, const SeedTool& tool);

// What the Maps panel says it edits: "Global maps" for target -1, else "Seed N's maps" with the
// seed's stable number (ui/session/seed_edits.h).
std::string maps_target_label(const Scene& scene, const SeedTool& tool, int target);

// The maps the target edits: the seed's own, or the global one where it has none.
const OpacityMapSettings& target_opacity_map(const Scene& scene, int target);
const ColourMapSettings& target_colour_map(const Scene& scene, int target);

// Stores an edited map for the target: the global map for -1, else the seed's own (which it
// then has, even if it used the global one before).
void set_target_opacity_map(Scene& scene, int target, OpacityMapSettings map);
void set_target_colour_map(Scene& scene, int target, ColourMapSettings map);

// The colour that stands for a seed's maps in the seed list: its colour map in the middle of
// where its opacity map peaks (the structure it shows). Null when the seed has no maps of its own.
std::optional<glm::dvec3> seed_swatch(const Scene& scene, int i, ValueRange range);

}  // namespace vs::ui
