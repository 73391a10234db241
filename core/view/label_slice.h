// The label map on the slicer's plane: the label of the voxel nearest each slice pixel's point.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/labels/label_volume.h"
#include "core/view/slice.h"

namespace vs {

// For every pixel centre of a w x h slice image of `plane` (row 0 at the top, as sample_slice),
// the label `map` (on `scan`'s grid) holds at the scan voxel nearest that point; 0 off the grid.
// Nearest, not interpolated: labels are categories, and a blend of 3 and 5 is not 4.
std::vector<std::uint16_t> sample_label_slice(const Volume& scan, const LabelVolume& map, const SlicePlane& plane,
                                              int w, int h);

// The label at the scan voxel nearest `world` (as probe_voxel finds it); nullopt off the grid.
std::optional<std::uint16_t> label_at(const Volume& scan, const LabelVolume& map, glm::dvec3 world);

}  // namespace vs
