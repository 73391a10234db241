// The HUD line under the render view: what the last render did (path, time, cache) and the UI's
// frame rate, or why the render failed. Kept off the image so screenshots of it compare.
#pragma once

#include "ui/session/explorer_state.h"

namespace vs::ui {

void hud_line(const RenderStatus& render);

}  // namespace vs::ui
