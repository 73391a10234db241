// Planes drawn over the render view, projected with the render's camera: the slicer's, where it
// cuts the volume box, and the plane a seed cuts with (outline and a faint fill).
#pragma once

#include <imgui.h>

#include "core/scene/scene.h"
#include "core/volume/volume.h"
#include "core/view/slice.h"

namespace vs::ui {

// Draws the polygon over the image drawn at [min, min + size] (image pixels scaled by
// size.y / image height), clipped to it, in `colour` (its fill a faint version of it).
void draw_slice_plane(ImDrawList* draw, const Scene& scene, const Volume& volume, const SlicePlane& plane, ImVec2 min,
                      ImVec2 size, ImU32 colour = IM_COL32(255, 200, 80, 200));

// The plane `seed` cuts with (ui/session/cut_edits.h), in red: its disc in the seed's sphere, or
// for an infinite seed where it cuts the box.
void draw_seed_cut_plane(ImDrawList* draw, const Scene& scene, const Volume& volume, const Seed& seed, ImVec2 min,
                         ImVec2 size);

}  // namespace vs::ui
