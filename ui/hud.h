// The HUD under the render view: what the last render did (path, time, cache), the UI's frame
// rate and the server's round trip when connected, or why the render failed. Kept off the
// image so screenshots of it compare.
#pragma once

#include "ui/session/explorer_state.h"

namespace vs::ui {

// Wraps onto up to `max_lines` lines of the available width, shortening its words where even
// those are too few (the tooltip has them all).
void hud_line(const RenderStatus& render, int max_lines = 1);

}  // namespace vs::ui
