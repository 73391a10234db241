// The k-d split of a grid into one box per rank, the voxels each box must hold, and the boxes' visibility order from a camera.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/volume/volume_part.h"

namespace vs {

// A k-d tree over the whole grid's continuous voxel coordinates [0, n-1]: each inner node cuts
// its box at an integer plane along one axis; the leaves are the parts' owned boxes
// (VolumePart::owned). Boxes of a k-d split are convex and the tree orders them exactly for
// any eye point (visibility_order).
struct GridSplit {
    struct Node {
        int axis = 0;
        int plane = 0;  // whole-grid voxel coordinate: `low` owns q < plane, `high` q >= plane
        // Children: >= 0 an inner node's index, < 0 the leaf of part ~child.
        int low = 0, high = 0;
    };
    glm::ivec3 dims{0};
    std::vector<GridBox> owned;  // one per part, in part order
    std::vector<Node> nodes;     // nodes[0] is the root; empty for a single part
};

// Splits a grid of `dims` voxels into `parts` boxes of near-equal voxel counts, halving the
// part count along the axis of most cells at each level (so the boxes stay near cubic and the
// surface a ray crosses between ranks stays small). Throws std::invalid_argument when the grid
// has fewer cells than parts along every axis it could cut, or parts < 1.
GridSplit split_grid(glm::ivec3 dims, int parts);

// The voxels part `owned` must hold for samples `ghost` voxels outside its inner faces
// (VolumePart::ghost), clipped to the grid.
GridBox held_box(const GridBox& owned, glm::ivec3 dims, int ghost);

// The parts front to back for a camera at `eye` (perspective) or looking along `forward`
// (orthographic, `eye` unused), both in whole-grid voxel coordinates: at every node the side
// the eye is on comes first. Front-to-back compositing in this order is exact.
std::vector<int> visibility_order(const GridSplit& split, const glm::dvec3& eye, const glm::dvec3& forward,
                                  bool orthographic);

}  // namespace vs
