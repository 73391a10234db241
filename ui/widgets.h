// Small ImGui helpers over plain data: each edits a value in place, shows its tooltip, and
// returns true on the frame the value changed.
#pragma once

#include <initializer_list>
#include <string>

#include <glm/vec3.hpp>

namespace vs::ui {

// SameLine() when an item `width` pixels wide still fits on the current line, else a new line:
// labels wrap instead of being clipped in a narrow pane.
void same_line_if_room(float width);
// Whether an item `width` pixels wide still fits on the current line after the last item.
bool room_on_line(float width);

// One status line: `lead`, then as many of `hints` as fit the pane's width; when some do not, a
// "(more)" whose tooltip lists them all, so nothing is cut mid-word at any width or text scale.
void hint_line(const std::string& lead, std::initializer_list<const char*> hints, bool dim);

// Shows `text` as the tooltip of the last item when it is hovered, wrapped, beside the item
// (right of it, else left, else above) rather than under the mouse, over the controls below.
void tooltip(const char* text);
// Shows `text` as a tooltip above the last item at the mouse's x (below it only when there is no
// room above), whatever is hovered: for a plot's readout, which the caller shows while hovered.
void tooltip_above(const char* text);

bool checkbox(const char* label, bool& value, const char* tip);
bool slider(const char* label, double& value, double lo, double hi, const char* tip,
            const char* format = "%.3f", bool logarithmic = false);
bool slider(const char* label, int& value, int lo, int hi, const char* tip);
bool drag3(const char* label, glm::dvec3& value, float speed, const char* tip);
bool colour3(const char* label, glm::dvec3& value, const char* tip);
// A direction as azimuth/elevation sliders (degrees); keeps the vector unit length.
bool direction(const char* label, glm::dvec3& dir, const char* tip);

}  // namespace vs::ui
