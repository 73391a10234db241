// A part of a volume already in memory, as one rank of a data-parallel render would hold it (tests, and one machine without a file to map).
#pragma once

#include "core/volume/grid_split.h"
#include "core/volume/volume.h"

namespace vs {

// The Volume of part `part` of `split` over `whole`: a copy of the voxels of its held box
// (held_box with `ghost`), with the part description set (Volume::set_part). Ranks that read
// their box from a file build the same thing without the whole volume (LoadOptions::box_of).
VolumePtr extract_part(const Volume& whole, const GridSplit& split, int part, int ghost);

// The measure the compact cells of `whole` are quantised by (both operators), which parts cut
// from it carry; a rank that holds only its part measures its owned voxels
// (measure_gradients) and the ranks combine theirs with combine_cells.
WholeCells whole_cells(const Volume& whole);
WholeCells combine_cells(const WholeCells& a, const WholeCells& b);

// The VolumePart of `owned` in a whole grid of `whole_dims` with `held` voxels, the whole
// grid's physical space and value range.
VolumePart describe_part(glm::ivec3 whole_dims, const GridBox& owned, const GridBox& held,
                         const PhysicalSpace& whole_space, ValueRange whole_range);

// The voxels whose samples `part` owns (VolumePart::owns at their centres), as indices into
// its held box: the boxes of a split's parts tile the whole grid's voxels, so statistics over
// them (range, histogram) add up to the whole volume's.
GridBox owned_voxels(const VolumePart& part);

}  // namespace vs
