// The data probe: the voxel nearest a world point, its value in data units and its coordinates.
#pragma once

#include <glm/vec3.hpp>

#include "core/volume/volume.h"

namespace vs {

struct ProbeSample {
    bool inside = false;   // the point lies within half a voxel of the grid
    glm::dvec3 world{0.0}; // the probed point (LPS mm)
    glm::ivec3 voxel{0};   // the nearest voxel's index (i, j, k)
    float value = 0.0f;    // that voxel's value, in the file's units (HU for calibrated CT)
};

// The nearest voxel to `world` (world -> grid through the volume's physical space, then grid /
// spacing rounded); `inside` false, and no value, when that falls off the grid. A part of a
// data-parallel volume (Volume::part) answers for the whole grid, `value` 0 unless it owns the
// voxel (its centre, VolumePart::owns, as owned_voxels counts it): the parts' values sum to the
// whole volume's.
ProbeSample probe_voxel(const Volume& volume, glm::dvec3 world);

}  // namespace vs
