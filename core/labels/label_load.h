// Reading a label map file onto a scan's grid.
#pragma once

#include <string>

#include "core/io/load_volume.h"
#include "core/labels/label_volume.h"

namespace vs {

// Reads `path` through load_volume (any format it reads: NRRD and 3D Slicer's .seg.nrrd, NIfTI,
// MetaImage, DICOM, image stacks; `options` as there, e.g. `frame` for a .seg.nrrd's layer and
// `cancel`, which the resampling heeds too),
// checks that it holds integer labels (integer_labels) and puts them on `scan`'s grid: as they
// are when the grids are the same (same_grid), else resampled through physical space
// (resample_labels), with a note saying so. Throws LabelError naming the file when it cannot be
// read, does not hold labels, or does not overlap the scan at all.
LabelVolume load_label_volume(const std::string& path, const Volume& scan, const LoadOptions& options = {});

}  // namespace vs
