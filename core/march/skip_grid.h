// Empty-space skipping: per 8^3 block the value range, and per frame which blocks are transparent.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/maps/transfer_function.h"
#include "core/volume/volume.h"

namespace vs {

// The min and max of every block's voxels, including the one-voxel apron that trilinear
// samples inside the block reach; built once per volume.
class BlockRanges {
public:
    static constexpr int kBlock = 8;
    explicit BlockRanges(const Volume& volume);
    // A block's value range. Min and max side by side: a lookup touches one cache line.
    struct Span {
        float lo, hi;
    };
    glm::ivec3 blocks() const { return blocks_; }
    std::size_t count() const { return spans_.size(); }
    const Span& span(std::size_t b) const { return spans_[b]; }
    const Span* spans() const { return spans_.data(); }
    std::size_t bytes() const { return spans_.size() * sizeof(Span); }
    // The index of the block holding voxel-space point (x, y, z), clamped to the grid: the
    // same block SkipGrid::block_of names.
    int index_of(float x, float y, float z) const {
        auto axis = [](float q, int n) {
            const int b = int(q * (1.0f / kBlock));
            return b < 0 ? 0 : (b < n ? b : n - 1);
        };
        return (axis(z, blocks_.z) * blocks_.y + axis(y, blocks_.y)) * blocks_.x + axis(x, blocks_.x);
    }

private:
    glm::ivec3 blocks_;
    std::vector<Span> spans_;
};
static_assert(sizeof(BlockRanges::Span) == 8, "one 64-bit lane per block in chunk_value_range");

// Which blocks classify to zero opacity under the current maps. A sample inside such a block
// has a value within the block's range, hence zero opacity whatever the matte (gamma scales
// zero), so skipping it changes nothing.
class SkipGrid {
public:
    // `origin`: the grid-space position of the volume's first voxel (a part's, in the whole
    // grid; 0 for a whole volume), so that block bounds are where the rays are.
    SkipGrid(const BlockRanges& ranges, const ClassificationTable& table, glm::dvec3 spacing,
             glm::dvec3 origin = glm::dvec3(0.0));

    bool transparent(glm::ivec3 b) const {
        return flags_[(std::size_t(b.z) * blocks_.y + b.y) * blocks_.x + b.x] != 0;
    }
    // The same for the block of index b (BlockRanges::index_of).
    bool transparent_block(int b) const { return flags_[std::size_t(b)] != 0; }
    // The value range of block b's voxels (with apron), for tests wider than transparent(b).
    void range(glm::ivec3 b, float& lo, float& hi) const {
        const std::size_t i = (std::size_t(b.z) * blocks_.y + b.y) * blocks_.x + b.x;
        lo = ranges_->span(i).lo;
        hi = ranges_->span(i).hi;
    }
    // The block holding voxel-space point q of this volume (clamped to the grid).
    glm::ivec3 block_of(glm::vec3 q) const {
        return glm::clamp(glm::ivec3(q * (1.0f / BlockRanges::kBlock)), glm::ivec3(0), blocks_ - 1);
    }
    // World-space bounds of block b.
    glm::dvec3 block_lo(glm::ivec3 b) const { return origin_ + glm::dvec3(b * BlockRanges::kBlock) * spacing_; }
    glm::dvec3 block_hi(glm::ivec3 b) const { return origin_ + glm::dvec3((b + 1) * BlockRanges::kBlock) * spacing_; }
    double transparent_fraction() const;

private:
    const BlockRanges* ranges_;  // outlives the grid (the render caches keep it per volume)
    glm::ivec3 blocks_;
    glm::dvec3 spacing_, origin_;
    std::vector<std::uint8_t> flags_;
};

}  // namespace vs
