// A loaded volume's voxels checked to be integer labels and kept at 8 or 16 bits.
#pragma once

#include <string>

#include "core/volume/volume.h"
#include "core/volume/voxel_storage.h"

namespace vs {

// The voxels of `file` (as load_volume read them) as labels: u8 storage when every value is at
// most 255, else u16, in the file's own grid and order. 8-bit unsigned data is shared, not
// copied. Throws LabelError naming `path` and the first offending voxel when a voxel is not an
// integer (a float with a fraction, a NaN or infinity), is negative, or is above 65535.
VoxelStorage integer_labels(const Volume& file, const std::string& path);

}  // namespace vs
