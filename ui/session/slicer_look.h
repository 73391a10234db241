// How the slicer is oriented and coloured: a standard plane or the view's, greyscale
// window/level or the render's colour map. Part of SlicerState, so a new volume starts afresh.
#pragma once

#include "core/maps/window_level.h"

namespace vs::ui {

// Axial, coronal, sagittal (core/view/standard_views.h), or perpendicular to the render view's
// direction as in the paper's slicer.
enum class SlicerOrientation { axial, coronal, sagittal, view };

struct SlicerLook {
    SlicerOrientation orientation = SlicerOrientation::axial;
    bool colour_map = false;     // false: greyscale through the window below
    WindowLevel window;
    bool window_set = false;     // false: take the volume's default window on the next frame
    UnitsSetting window_units = UnitsSetting::automatic;  // the volume.units the default was taken for
};

}  // namespace vs::ui
