// The segments of a 3D Slicer .seg.nrrd: each one's layer and label value, and the label it takes where the layers are merged into one map.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/volume/voxel_storage.h"

namespace vs::labels {

// The layer argument that asks for every layer, merged (SegmentLayout), instead of one.
constexpr int kMergedLayers = -1;

// One Segment<N>_ group of the header.
struct Segment {
    std::string name;                // _Name, else _ID
    std::optional<glm::vec3> colour;  // _Color ("r g b" in 0..1)
    int layer = 0;                   // _Layer; older files state none and keep one segment a layer
    std::uint16_t value = 1;         // _LabelValue; older files' segments are their layer's 1s
    bool value_implied = false;      // the header states no _LabelValue
    std::uint16_t merged = 1;        // its label in the merged map (SegmentLayout)
};

// Slicer keeps segments that overlap on layers (a fourth, "list" axis of the file), and numbers
// each layer's segments on their own, so two layers often both use label 1. One map cannot hold
// a voxel in two segments, so the layers are merged: every segment keeps its own value unless a
// segment before it (in layer order, then header order) already has that value, and then takes
// the next value above every value the file uses. Where segments overlap, the later layer's is
// drawn (merge_segment_layer).
struct SegmentLayout {
    std::vector<Segment> segments;  // in header order
    int layers = 1;                 // one past the highest layer named
    int renumbered = 0;             // segments whose merged label differs from their value
};

// Parses the header's segments. Throws LabelError naming the file and the key for an unreadable
// header, a key that is not an integer or colour, two segments of one layer with one value, or
// more segments than 16-bit labels can number once merged; a header naming no segment gives an
// empty layout.
SegmentLayout read_segment_layout(const std::string& path);

// Draws layer `layer`'s labels (u8 or u16, on the grid of every layer) over `merged`, each
// nonzero voxel taking its merged label, so later layers lie over earlier ones: `merged` is
// empty before the first layer and is made then, u8 while every merged label fits in 8 bits.
// Adds to `overlaps` the voxels an earlier layer had labelled. One layer at a time, so a map of
// many layers never holds more than the merged map and one layer.
void merge_segment_layer(const SegmentLayout& layout, int layer, const VoxelStorage& labels, VoxelStorage& merged,
                         std::size_t& overlaps);

}  // namespace vs::labels
