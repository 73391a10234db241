// Edits the explorer makes to a scene on the user's behalf: the cut normal, the view reset, and
// the scene a newly opened volume starts with (seed edits: ui/session/seed_edits.h). No ImGui or GL here.
#pragma once

#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "core/view/slice.h"

namespace vs::ui {

// The slice plane's normal turned away from the scene's viewer (dot with camera forward >= 0).
glm::dvec3 cut_normal_for(const Scene& scene, const SlicePlane& plane);

// The view the scene opened with: camera direction from `initial`, target, height and distance
// back to their defaults.
void reset_view(Scene& scene, const Scene& initial);

// Centres the camera on `seed` without turning it; a finite seed fills about 70% of the view
// height (an orthographic height, or a perspective distance, of three radii).
void frame_seed(Scene& scene, const Seed& seed);

// The scene for a volume opened by path: the current settings, camera and seeds reset; the maps
// kept when they suit the new value range, else a bone colour map and an opacity ramp.
Scene scene_for_new_volume(const Scene& current, const VolumeSettings& volume);

}  // namespace vs::ui
