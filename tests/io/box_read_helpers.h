// Box reads (LoadOptions::box_of) against the whole read with the box copied out: the boxes to try
// and the comparison every format's box test makes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/io/load_volume.h"

namespace vs::test {

// The boxes every format is read by for a grid of `dims`: the held boxes (ghost 3) of splits
// into 2, 3 and 4 parts, a box touching no border of the grid, and a single slab of z.
std::vector<GridBox> boxes_to_try(glm::ivec3 dims);

// Options that read `box`, expecting box_of to be called once with the grid `whole_dims`.
LoadOptions box_options(LoadOptions options, const GridBox& box, glm::ivec3 whole_dims);

// Expects `box_read` to equal `expected` exactly: dims, element type, source type, every voxel
// (bit for bit), spacing, physical space within 1e-9, range, notes, modality, calibration,
// frame count and name.
void expect_same_volume(const Volume& box_read, const Volume& expected);

// Loads `path` whole with `options`, then for each of boxes_to_try reads the box alone and
// expects it to equal copy_box of the whole read; `load` is the loader (load_volume, or the
// scene-level one). Returns how many boxes were compared.
using Loader = std::function<VolumePtr(const LoadOptions&)>;
int expect_box_reads_match(const Loader& load, const LoadOptions& options = {});
int expect_box_reads_match(const std::string& path, const LoadOptions& options = {});

}  // namespace vs::test
