// The value range and histogram of a box of a volume's voxels (a rank's owned voxels; the whole volume for Volume::histogram).
#pragma once

#include <cstdint>
#include <vector>

#include "core/volume/volume.h"
#include "core/volume/volume_part.h"

namespace vs {

// The smallest and largest voxel of `box` (indices into the volume's own grid, inside it and
// not empty). Non-finite float voxels were replaced by the minimum when the volume was built,
// so every voxel counts.
ValueRange box_range(const Volume& volume, const GridBox& box);

// `bins` equal bins over `range` counting the voxels of `box`: the bins Volume::histogram
// gives when `box` is the whole grid and `range` the volume's range, so the counts of boxes
// that tile a grid add up to the whole grid's.
std::vector<std::uint64_t> box_histogram(const Volume& volume, const GridBox& box, ValueRange range, int bins);

}  // namespace vs
