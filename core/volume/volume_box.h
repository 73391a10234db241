// A box of a volume's voxels as a volume of its own, placed where the box sits in physical space.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/volume/volume.h"
#include "core/volume/volume_part.h"

namespace vs {

// The voxels of `box` (whole-grid indices, inside the grid) copied at their own width into a
// new Volume whose physical space puts them where they were; name, modality, calibration and
// notes are kept. Throws std::invalid_argument for an empty box or one outside the grid.
std::shared_ptr<Volume> copy_box(const Volume& volume, const GridBox& box);

// Why `box` cannot be a box of a grid of `dims` voxels ("volume box is empty", "volume box [lo, hi)
// along axis a is outside the grid of n voxels"), or nothing when it is one.
std::optional<std::string> box_problem(const GridBox& box, glm::ivec3 dims);

// "[0, 64) x [0, 32) x [10, 20)": a box as its messages name it.
std::string box_text(const GridBox& box);

// The physical space of a box of a grid whose first voxel is `box_lo`.
PhysicalSpace box_space(const PhysicalSpace& space, glm::dvec3 spacing, glm::ivec3 box_lo);

}  // namespace vs
