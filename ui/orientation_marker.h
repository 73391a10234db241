// The render view's orientation marker: the world axes as seen by the camera, labelled with
// their anatomical directions (L, P, S) or, without anatomy, x, y, z.
#pragma once

#include <imgui.h>

#include "core/view/camera.h"

namespace vs::ui {

// Draws the marker centred at `centre`, axes `length` pixels long at most.
void draw_orientation_marker(ImDrawList* draw, ImVec2 centre, float length, const Camera& camera, bool anatomical);

}  // namespace vs::ui
