// The colour map maker: a gradient bar with draggable keys, colour pickers, presets, RGB/Oklab
// interpolation and ParaView JSON import/export. Edits plain ColourMapSettings.
#pragma once

#include "core/scene/scene.h"

namespace vs {

// Draws inside the current ImGui window at the full available width; `range` is the volume's
// value range. Returns true on the frame the map changed.
bool colour_map_editor(const char* id, ColourMapSettings& map, ValueRange range);

}  // namespace vs
