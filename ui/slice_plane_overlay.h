// The slicer's plane drawn over the render view: where it cuts the volume box (outline and a
// faint fill), projected with the render's camera.
#pragma once

#include <imgui.h>

#include "core/scene/scene.h"
#include "core/volume/volume.h"
#include "core/view/slice.h"

namespace vs::ui {

// Draws the polygon over the image drawn at [min, min + size] (image pixels scaled by
// size.y / image height), clipped to it.
void draw_slice_plane(ImDrawList* draw, const Scene& scene, const Volume& volume, const SlicePlane& plane, ImVec2 min,
                      ImVec2 size);

}  // namespace vs::ui
