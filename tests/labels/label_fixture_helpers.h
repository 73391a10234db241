// Label map fixtures: grids placed in world space, a labelled ball on them, scans in memory.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/volume/volume.h"
#include "oriented_fixture_helpers.h"

namespace vs::test {

// A grid of `dims` x `spacing` whose axes run along the columns of `directions` from `origin` (LPS),
// all values 0.
StoredGrid placed_grid(glm::ivec3 dims, glm::dvec3 spacing, glm::dmat3 directions, glm::dvec3 origin);

// The world ball every geometry test labels: centre and radius in mm.
struct Ball {
    glm::dvec3 centre{29.0, 16.0, 16.0};
    double radius = 8.0;
    bool contains(glm::dvec3 p) const;
};
// `g` with `label` at every voxel whose centre lies in the ball (and 0 elsewhere).
StoredGrid with_ball(StoredGrid g, const Ball& ball, float label);

// The world point of voxel (i, j, k) of `g`.
glm::dvec3 voxel_world(const StoredGrid& g, glm::ivec3 index);

// The scan the loading tests put labels on: 40x36x30, anisotropic, off the origin, i reversed
// (toward the right), so a map's or a part's placement in world space counts.
StoredGrid label_scan_grid();

// A scan in memory on `g` (its values, spacing and physical space), as a loader would make it.
VolumePtr scan_volume(const StoredGrid& g);

// Runs `action` and expects a LabelError whose message contains every one of `parts`.
void expect_label_error(const std::function<void()>& action, const std::vector<std::string>& parts);

// A rotation by `degrees` about the unit `axis`.
glm::dmat3 rotation(glm::dvec3 axis, double degrees);

}  // namespace vs::test
