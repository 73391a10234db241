// Draggable bars between the explorer's panes (Dear ImGui 1.86 has no docking): each is a thin
// borderless window over the border it moves.
#pragma once

#include <imgui.h>

#include "ui/panes.h"
#include "ui/session/explorer_state.h"
#include "ui/session/pane_sizes.h"

namespace vs::ui {

// A bar over [min, max]; while dragged, adds the mouse motion along its axis (x for a vertical
// bar, y for a horizontal one) to `offset`. Returns 1 while it moved, 2 on the frame it was
// released after moving, 0 otherwise. Records its rectangle under `id` in `rects`.
int splitter(const char* id, ImVec2 min, ImVec2 max, bool vertical, float& offset, PaneRects& rects);

// The three bars of the layout (Controls | views, slicer | render, views / Maps), turning their
// drags into new fractions; true on the frame a drag ended (the sizes are then worth saving).
bool pane_splitters(const Layout& layout, PaneSizes& sizes, PaneRects& rects);

}  // namespace vs::ui
