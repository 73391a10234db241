// The explorer's view actions, GL-free: standard views, "reset view" to the camera the scene
// opened with, the slicer's planes and window, "reset maps", and the scale bar's length.
#pragma once

#include <optional>
#include <string>

#include "core/view/standard_views.h"
#include "ui/session/explorer_state.h"

namespace vs::ui {

// The scene camera set to a standard view of the volume, fitted to the image's aspect.
void show_standard_view(EditedScene& scene, SlicerState& slicer, StandardView view);

// Back to the camera the scene file or the default view gave when the scene was opened.
void reset_to_opened_view(EditedScene& scene, SlicerState& slicer);

// The slicer's plane for an orientation: a standard plane through the data centre, or the plane
// facing the render camera.
SlicePlane slicer_plane(const Scene& scene, const Volume& v, SlicerOrientation orientation);

// The orientation whose plane the slicer shows, judged from the plane itself (its normal along the
// orientation's, either way round), so a plane restored from a session or turned by hand is
// labelled truthfully; `preferred` wins when it matches too (an axis-aligned view is also
// axial, coronal or sagittal). Nullopt when the plane matches none.
std::optional<SlicerOrientation> shown_orientation(const Scene& scene, const Volume& v, const SlicePlane& plane,
                                                   std::optional<SlicerOrientation> preferred = std::nullopt);

// The volume's default window when none is set yet, or when volume.units has changed since it
// was taken (called once a frame by the slicer).
void ensure_slicer_window(const EditedScene& scene, SlicerState& slicer);

// The maps the volume would open with (core/maps/map_choice.h); returns the note for the user.
std::string reset_maps(EditedScene& scene);

// What the values measure set to `units` (scene key volume.units) and the maps chosen again for
// it (the slicer's window follows in ensure_slicer_window); returns the maps' note.
std::string set_value_units(EditedScene& scene, UnitsSetting units);

// The longest "round" length (1, 2 or 5 times a power of ten) not above `longest`, for a scale
// bar that may be at most that long; 0 for a non-positive or non-finite input.
double scale_bar_length(double longest);

}  // namespace vs::ui
