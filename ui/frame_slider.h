// The frame slider for 4-D files (time series, multi-component data), at the top of Controls.
#pragma once

#include "ui/session/explorer_state.h"

namespace vs::ui {

// Draws nothing for a 3-D volume. Each frame is a whole volume read, so the slider shows the
// frame under the cursor while dragged and asks for it (files.requested_volume) once, on release.
void frame_slider(const EditedScene& st, FileSession& files, PaneRects& rects);

}  // namespace vs::ui
