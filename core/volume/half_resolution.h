// A volume at half resolution (each voxel the mean of a 2x2x2 group), for the progressive preview.
#pragma once

#include <memory>

#include "core/volume/volume.h"

namespace vs {

// Voxel (i, j, k) is the mean of voxels 2i..2i+1, 2j..2j+1, 2k..2k+1 of `fine` (an odd axis's
// last voxel averages its one fine voxel with itself), so it sits at the group's centre: fine
// voxel coordinates (2i + 0.5, 2j + 0.5, 2k + 0.5), and the spacing is twice the fine one.
// Float voxels (a mean of integers is not one); the source type and range are the mean's own.
// Needs every axis of `fine` at least 2 voxels long.
std::shared_ptr<const Volume> half_resolution(const Volume& fine);

}  // namespace vs
