// The information pane (dims, type, spacing, origin, orientation, range, percentiles, memory,
// source, modality, the selected label's statistics) and the maps-on-open controls (keep maps,
// reset maps).
#pragma once

#include "ui/session/explorer_state.h"

namespace vs::ui {

// A collapsing section in the current window, ending with "Keep maps" and "Reset maps"; true
// when the maps changed. With a label map, the selected label's statistics (measured once, when
// the map loaded) follow the volume's rows. Over a connection (`link`), the server's memory: each
// rank's peak resident set, as its last render reported it.
bool info_pane(EditedScene& scene, const LabelTool& labels, FileSession& files, Message& message, PaneRects& rects,
               const WorkerLink& link);

}  // namespace vs::ui
