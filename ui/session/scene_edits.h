// Edits the explorer makes to a scene on the user's behalf: framing a seed and the scene a newly
// opened volume starts with (seed edits: ui/session/seed_edits.h; the cut: ui/session/cut_edits.h).
// No ImGui or GL here.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "core/scene_file/scene_volume.h"
#include "core/view/slice.h"

namespace vs::ui {

// Centres the camera on `seed` without turning it; a finite seed fills about 70% of the view
// height (an orthographic height, or a perspective distance, of three radii).
void frame_seed(Scene& scene, const Seed& seed);

// The scene for `opened`, a volume opened by path: the current settings, with the default view
// of the volume (core/view/standard_views.h), no seeds, and the maps chosen for the volume
// (core/maps/map_choice.h), unless `keep_maps` and the current maps suit the new value range.
// `maps_note` (if given) receives what was done with the maps, for the user.
Scene scene_for_new_volume(const Scene& current, const LoadedScene& opened, bool keep_maps = false,
                           std::string* maps_note = nullptr);

}  // namespace vs::ui
