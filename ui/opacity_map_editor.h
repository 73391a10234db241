// The opacity map maker: a curve over the log-scaled histogram with draggable points, linear or
// monotone-cubic interpolation, templates, presets, a log opacity axis, and save/load.
#pragma once

#include <cstdint>
#include <vector>

#include "core/scene/scene.h"

namespace vs {

// Draws inside the current ImGui window at the full available width. `histogram` holds counts
// in equal bins over `range` (Volume::histogram); it may be empty. Returns true on a change.
bool opacity_map_editor(const char* id, OpacityMapSettings& map, ValueRange range,
                        const std::vector<std::uint64_t>& histogram);

}  // namespace vs
