// A scale bar for a view: a round length of world millimetres as a bar with its label.
#pragma once

#include <imgui.h>

namespace vs::ui {

// Draws the bar in the bottom-right corner of [min, max], at most a quarter of its width long,
// for a view where one screen pixel spans `mm_per_pixel` world units.
void draw_scale_bar(ImDrawList* draw, ImVec2 min, ImVec2 max, double mm_per_pixel);

}  // namespace vs::ui
