// A box of a volume's voxels as a volume of its own, placed where the box sits in physical space.
#pragma once

#include <memory>

#include "core/volume/volume.h"
#include "core/volume/volume_part.h"

namespace vs {

// The voxels of `box` (whole-grid indices, inside the grid) copied at their own width into a
// new Volume whose physical space puts them where they were; name, modality, calibration and
// notes are kept. Throws std::invalid_argument for an empty box or one outside the grid.
std::shared_ptr<Volume> copy_box(const Volume& volume, const GridBox& box);

// The physical space of a box of a grid whose first voxel is `box_lo`.
PhysicalSpace box_space(const PhysicalSpace& space, glm::dvec3 spacing, glm::ivec3 box_lo);

}  // namespace vs
