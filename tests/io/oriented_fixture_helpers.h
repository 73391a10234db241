// One asymmetric object in world space, stored on grids of different orientation, written in each format.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/volume/physical_space.h"
#include "core/volume/scalar_type.h"

namespace vs::test {

// A grid as a file stores it: sizes, spacing, where it sits in LPS, values x fastest.
struct StoredGrid {
    glm::ivec3 dims{1};
    glm::dvec3 spacing{1.0};
    PhysicalSpace space;
    std::vector<float> values;
};

// How the same world box is stored: grid axis a runs along signed world axis axis[a] (0 x,
// 1 y, 2 z) with sign[a]; the origin is placed so that the grid covers the same box.
struct Storage {
    const char* name;
    glm::ivec3 axis;
    glm::ivec3 sign;
};

// identity, flipped (x and z reversed), axis-cycled (i->y, j->z, k->x, with y and x reversed),
// and mirrored (x reversed alone, a left-handed grid). The first three are right-handed.
const std::vector<Storage>& storages();

// The world object: a few blobs of different sizes at asymmetric places in the world box
// [0, (n-1) s] of `world_dims` x `world_spacing`, sampled at the voxel centres of `storage`.
double world_object(glm::dvec3 p);
StoredGrid store_object(const Storage& storage, glm::ivec3 world_dims, glm::dvec3 world_spacing);

// Writers with each format's own library or layout, the samples as `type` (f32 unless said:
// label maps are written as integers). `nrrd_space` is teem's name ("RAS", "LPS"); `key_values`
// become the NRRD header's "key:=value" lines.
void write_nrrd_oriented(const std::string& path, const StoredGrid& g, const std::string& nrrd_space,
                         ScalarType type = ScalarType::f32,
                         const std::vector<std::pair<std::string, std::string>>& key_values = {});
// NIfTI-1 with the geometry in the sform (code 1), or with `use_qform` in the qform alone.
void write_nifti_oriented(const std::string& path, const StoredGrid& g, bool use_qform,
                          ScalarType type = ScalarType::f32);
void write_metaimage_oriented(const std::string& path, const StoredGrid& g);
// One CT slice file per k, int16 (values rounded), IPP/IOP from the grid; right-handed grids only.
void write_dicom_oriented(const std::string& folder, const StoredGrid& g);

}  // namespace vs::test
