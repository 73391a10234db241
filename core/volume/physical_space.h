// Where a volume's grid sits in the patient's physical space (LPS millimetres): origin and axes.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace vs {

// "Grid space" is voxel index times spacing, with the first voxel's centre at 0 and the axes
// along x, y, z: where the kernels sample. "World space" is the file's physical space, LPS
// millimetres as ITK and DICOM use it: world = origin + directions * grid (core/README.md,
// Coordinates). The directions are orthonormal, so the map is rigid: distances, steps and
// angles are the same in both spaces, and rays are moved into grid space rather than the data
// resampled. A file without orientation keeps the identity, so world = grid.
struct PhysicalSpace {
    glm::dvec3 origin{0.0};
    // Columns: the unit world directions of the i, j and k axes.
    glm::dmat3 directions{1.0};
    // True when the file stated a patient orientation (so "anterior" and "superior" mean something).
    bool anatomical = false;

    bool is_identity() const;
    glm::dvec3 world_from_grid(glm::dvec3 g) const { return origin + directions * g; }
    glm::dvec3 grid_from_world(glm::dvec3 p) const;
    glm::dvec3 world_direction(glm::dvec3 grid_dir) const { return directions * grid_dir; }
    glm::dvec3 grid_direction(glm::dvec3 world_dir) const;

    // nullptr when usable, else what is wrong: non-finite entries, or directions that are not
    // orthonormal within 1e-4 (a sheared grid, e.g. a tilted CT gantry, would need resampling).
    const char* problem() const;

    bool operator==(const PhysicalSpace&) const = default;
};

// Three letters, one per grid axis i, j, k: the anatomical direction (L/R, P/A, S/I in LPS)
// that the axis points toward most, as DICOM viewers and nifticlib name them ("to" letters).
// The identity is "LPS"; a NIfTI-style RAS grid is "RAS".
std::string orientation_code(const PhysicalSpace& space);

// The inverse for signed-permutation grids: the directions that `code` names, one "to" letter
// per grid axis (up to three; axes past the code keep the identity). std::nullopt, with
// `problem` saying why, when a letter is not one of L/R, P/A, S/I or a pair is used twice.
std::optional<glm::dmat3> directions_from_code(std::string_view code, std::string* problem = nullptr);

}  // namespace vs
