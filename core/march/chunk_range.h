// A chunk's conservative value range before it is sampled: what lets the lazy cache skip it exactly.
#pragma once

#include <cstdint>
#include <limits>

#include "core/march/ray_sampler.h"
#include "core/march/skip_grid.h"

namespace vs {

// The range [lo, hi] of every value n samples at voxel-space positions (qx, qy, qz) from
// RaySampler::positions can take: the union of the value ranges of the blocks they fall in (each with the one-voxel apron that
// trilinear samples reach). The block of a sample is then the block its cells are read from;
// a position a rounding error away from a block face reads the neighbouring voxel with a
// weight of that error, which moves the value by far less than the one-entry margin
// ClassificationTable::transparent_between adds.
inline void chunk_value_range(const BlockRanges& ranges, const float* qx, const float* qy, const float* qz, int n,
                              float& lo, float& hi) {
    constexpr int kLanes = RaySampler::kLanes;
    alignas(64) int block[kLanes];
    for (int j = 0; j < n; ++j) block[j] = ranges.index_of(qx[j], qy[j], qz[j]);
    const float* mins = ranges.min().data();
    const float* maxs = ranges.max().data();
    // Every sample's block, repeats included: selects the vectoriser turns into gathers and
    // min/max beat skipping repeats with a branch that mispredicts at every block face.
    float a = std::numeric_limits<float>::infinity(), b = -a;
    for (int j = 0; j < n; ++j) {
        const float mn = mins[block[j]], mx = maxs[block[j]];
        a = mn < a ? mn : a;
        b = mx > b ? mx : b;
    }
    lo = a;
    hi = b;
}

}  // namespace vs
