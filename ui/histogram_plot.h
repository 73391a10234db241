// Drawing helpers shared by the map makers: a histogram as bars, and a map-file path row.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

namespace vs::ui {

// Bars of `heights` (each in [0, 1]) spread evenly across [min, max] in screen pixels.
void draw_histogram(ImDrawList* draw, ImVec2 min, ImVec2 max, const std::vector<float>& heights, ImU32 colour);

// A path field with two buttons; returns 1 when the first was pressed, 2 for the second, else 0.
// `path` is kept by the caller between frames.
int path_row(const char* label, std::string& path, const char* first, const char* second);

}  // namespace vs::ui
