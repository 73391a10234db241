// The data probe in both views: the value under the cursor in data units (HU for calibrated
// CT) with its voxel and world coordinates; in the render view, at the first visible surface.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <imgui.h>

#include "core/scene/scene.h"
#include "core/view/data_probe.h"
#include "ui/session/explorer_state.h"

namespace vs::ui {

// "1043 HU  voxel (12, 40, 7)  world (12.0, 40.0, 14.0) mm", or "outside the data".
// `facts` knows the volume's units.
std::string probe_text(VolumeFactsCache& facts, const Volume& volume, UnitsSetting units, const ProbeSample& sample);

// The probe text on a dark band along the top of a view.
void draw_probe_label(ImDrawList* draw, ImVec2 min, ImVec2 max, const std::string& text);

}  // namespace vs::ui
