// The render view's standard-view buttons and keys, and the slicer's toolbar (orientation,
// greyscale window/level or colour map, CT window presets, auto-levels).
#pragma once

#include "ui/session/explorer_state.h"

namespace vs::ui {

// A P L R S I and Reset view, on the current line; true when the camera changed.
bool view_buttons(EditedScene& scene, SlicerState& slicer, PaneRects& rects);
// Shift+A, P, L, R, S, I: the standard views (R alone resets the view, in the explorer).
bool standard_view_keys(EditedScene& scene, SlicerState& slicer);
// The slicer's toolbar line; changes to the look set slicer.maps_changed or .placed.
void slicer_toolbar(EditedScene& scene, SlicerState& slicer, PaneRects& rects);

}  // namespace vs::ui
