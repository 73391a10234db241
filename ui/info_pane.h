// The information pane (dims, type, spacing, origin, orientation, range, percentiles, memory,
// source, modality) and the maps-on-open controls (keep maps, reset maps).
#pragma once

#include "ui/session/explorer_state.h"

namespace vs::ui {

// A collapsing section in the current window, ending with "Keep maps" and "Reset maps"; true
// when the maps changed.
bool info_pane(EditedScene& scene, FileSession& files, Message& message, PaneRects& rects);

}  // namespace vs::ui
