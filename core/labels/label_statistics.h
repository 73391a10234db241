// Per-label measurements of the scan: how many voxels, what volume, and the scan's values inside.
#pragma once

#include <cstdint>
#include <vector>

#include "core/labels/label_volume.h"
#include "core/volume/volume.h"

namespace vs {

struct LabelStatistics {
    std::uint16_t value = 0;
    std::uint64_t voxels = 0;
    double volume_mm3 = 0.0;  // voxels * the product of the scan's spacings
    double mean = 0.0, min = 0.0, max = 0.0;  // the scan's values over the label's voxels
};

// One entry per label `map` holds (LabelVolume::present(), ascending; not the background 0),
// from one parallel pass over the scan and the map together. The pass is split into a fixed
// number of slabs whatever the thread count, summed in order, so the means are the same bits on
// every run. Throws std::invalid_argument when `map` is not on `scan`'s grid.
std::vector<LabelStatistics> label_statistics(const LabelVolume& map, const Volume& scan);

}  // namespace vs
