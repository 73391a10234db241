// Reading a label map file onto a scan's grid.
#pragma once

#include <string>

#include "core/io/load_volume.h"
#include "core/labels/label_volume.h"
#include "core/labels/segment_layout.h"

namespace vs {

// Reads `path` through load_volume (any format it reads: NRRD and 3D Slicer's .seg.nrrd, NIfTI,
// MetaImage, DICOM, image stacks; `options` as there, e.g. `cancel`, which the resampling heeds
// too; `options.frame` is replaced by `layer`). A layered .seg.nrrd has every layer read and
// merged into one map (labels::SegmentLayout, with a note), unless `layer` names one; any other
// file of several frames has its first read, or `layer`.
// checks that it holds integer labels (integer_labels) and puts them on `scan`'s grid: as they
// are when the grids are the same (same_grid), else resampled through physical space
// (resample_labels), with a note saying so. Throws LabelError naming the file when it cannot be
// read, does not hold labels, or does not overlap the scan at all.
// A part of a data-parallel scan (Volume::part) reads only its held box of a file on the whole
// scan's grid, and is not refused when it alone misses the map: the caller sums
// LabelVolume::voxels_inside over the parts and refuses with label_overlap_problem when the sum is 0.
LabelVolume load_label_volume(const std::string& path, const Volume& scan, const LoadOptions& options = {},
                              int layer = labels::kMergedLayers);

// "PATH: the label map does not overlap the scan: ...".
std::string label_overlap_problem(const std::string& path);

}  // namespace vs
