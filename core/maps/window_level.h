// The slicer's greyscale window/level: the mapping, CT window presets in Hounsfield units, and
// percentile auto-levels for data without calibrated units.
#pragma once

#include <string>
#include <vector>

#include "core/maps/map_settings.h"
#include "core/volume/volume.h"

namespace vs {

struct WindowLevel {
    double level = 0.0;  // the value shown mid-grey
    double width = 1.0;  // the span from black to white (> 0)
    bool operator==(const WindowLevel&) const = default;
};

// Grey in [0, 1]: black at level - width / 2, white at level + width / 2, linear between.
double window_grey(double value, WindowLevel w);

struct WindowPreset {
    std::string name;
    WindowLevel window;  // Hounsfield units
};

// The usual CT windows: brain 40/80, soft tissue 50/350, bone 400/1800, lung -600/1500.
const std::vector<WindowPreset>& ct_window_presets();

// Black and white at the lo and hi percentiles of the values (1 % and 99 % by default).
WindowLevel percentile_window(const Volume& volume, double lo = 0.01, double hi = 0.99);

// The window a volume opens with: soft tissue for data in Hounsfield units (as
// value_units(volume, units) decides them), else percentiles.
WindowLevel default_window(const Volume& volume, UnitsSetting units = UnitsSetting::automatic);

// A drag of (dx, dy) pixels in a view h pixels tall: right widens, down raises the level (as
// most viewers do); a full view height changes either by the volume's value span.
WindowLevel drag_window(WindowLevel w, double dx, double dy, int h, ValueRange range);

}  // namespace vs
