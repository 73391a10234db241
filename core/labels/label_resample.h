// Labels moved from their own grid into the scan's, through physical space, nearest neighbour.
#pragma once

#include <atomic>
#include <cstddef>

#include "core/volume/volume.h"
#include "core/volume/voxel_storage.h"

namespace vs {

// True when `a` and `b` have the same dimensions and their spacings, origins and directions
// agree within 1e-6 (mm, or unit-vector components): their voxels are then the same points.
bool same_grid(const Volume& a, const Volume& b);

struct ResampledLabels {
    VoxelStorage labels;     // on the scan's grid, the input's element type (u8 or u16)
    std::size_t inside = 0;  // how many scan voxel centres fell inside the label grid
    bool cancelled = false;  // the caller's cancel flag stopped the pass: the labels are incomplete
};

// For every voxel centre of `scan`, its world point (scan.physical_space().world_from_grid of
// index * spacing), the label grid's index of that point by `label_grid`'s own physical space and
// spacing, rounded to the nearest voxel; a point outside the label grid gets 0. `labels` (u8 or
// u16) are `label_grid`'s voxels. Parallel over the scan's slices; when `cancel` becomes true the
// remaining slices are skipped and `cancelled` is set in the result.
ResampledLabels resample_labels(const VoxelStorage& labels, const Volume& label_grid, const Volume& scan,
                                const std::atomic<bool>* cancel = nullptr);

}  // namespace vs
