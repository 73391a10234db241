// A file's voxel axes in physical space (LPS mm per voxel step) turned into spacing plus PhysicalSpace.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/io/loader_support.h"

namespace vs::io {

// What a header says about where its grid sits: spacing and the rigid map to LPS millimetres.
struct FileGeometry {
    glm::dvec3 spacing{1.0};
    PhysicalSpace space;
};

// Which grid axes a header gives a direction for, and under which field name (for notes).
struct AxisSource {
    const char* field = "the axis directions";  // "space directions", "sform", "ImageOrientationPatient", ...
    unsigned given = 0b111;                      // bit a: the file states axis a's direction
};

// The geometry of axis vectors `axes` (column a: the LPS step of one voxel along grid axis a)
// and the first voxel's centre `origin` (core/README.md, Coordinates). Spacing is each column's
// length and the directions are the normalised columns. A column the file gives no direction
// for (not in `source.given`: a 2D image's third axis, NRRD's "none") is completed perpendicular
// to the others with spacing `fallback_spacing[a]`. Sheared axes (not perpendicular within 1e-4)
// are refused through `ctx`, naming the angle: a sheared grid would need resampling, which the
// renderer never does. Degenerate directions (a given column that is zero, or two parallel
// columns) say nothing about the patient: the grid is then placed unrotated at `origin`, not
// anatomical, with the known lengths as spacing, and a note naming `source.field` says so.
FileGeometry geometry_from_axes(const LoadContext& ctx, const glm::dmat3& axes, glm::dvec3 origin,
                                bool anatomical, glm::dvec3 fallback_spacing = glm::dvec3(1.0),
                                const AxisSource& source = {});

// RAS (NIfTI's space) to LPS and back: negate x and y. An involution.
inline glm::dvec3 lps_from_ras(glm::dvec3 p) { return {-p.x, -p.y, p.z}; }

// `file` with the options' spacing / origin / orientation overrides applied; each one that
// changes what the file said adds a sentence to `notes`, naming `source`. Throws
// std::invalid_argument for an orientation code that names no grid.
FileGeometry overridden_geometry(const FileGeometry& file, const LoadOptions& options, const std::string& source,
                                 std::vector<std::string>& notes);

// Makes a volume and hands it its physical space (after overrides), modality and what the file
// states its values measure before it is shared. `nx`, `ny`, `nz` are the file's grid; after a
// LoadContext::read_box the voxels are the box's and the volume is the box, placed as copy_box
// places a box of the whole.
VolumePtr make_volume(const LoadContext& ctx, int nx, int ny, int nz, const FileGeometry& geometry,
                      VoxelStorage voxels, ScalarType source_type, std::string modality = {},
                      ValueCalibration calibration = {});

}  // namespace vs::io
