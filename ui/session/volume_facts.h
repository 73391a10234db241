// Facts about the open volume that take a pass over its voxels (units, percentiles), worked out
// once per volume rather than every frame: the fine histogram they need would otherwise evict
// the maps pane's coarse one from the volume's one-entry cache each frame.
#pragma once

#include <cstdint>

#include "core/maps/map_choice.h"

namespace vs::ui {

struct VolumeFacts {
    std::uint64_t volume_id = 0;
    UnitsSetting setting = UnitsSetting::automatic;  // the scene's volume.units these were decided with
    ValueUnits units = ValueUnits::relative;
    UnitsDecision decision;                          // units, and whether stated, guessed or set
    double p1 = 0.0, p50 = 0.0, p99 = 0.0;  // percentiles of the values
    std::uint64_t bytes = 0;                // the voxels at their own width
    bool mapped = false;                    // the voxels are a map of the file, not a copy
    bool auto_keeps_cells = false;          // sampling.gradient_storage "auto" resolves to cells
};

// Remembers the facts of the last volume asked about (the explorer keeps one in its state).
class VolumeFactsCache {
public:
    // The facts of `volume` with its units decided under the scene's volume.units `units`.
    const VolumeFacts& of(const Volume& volume, UnitsSetting units);

private:
    VolumeFacts facts_;
};

}  // namespace vs::ui
