// What a render of each scene keeps resident besides the sample cache, in bytes per voxel.
#pragma once

#include <cstddef>
#include <string>

#include "bench_scenes.h"

namespace vs::bench {

struct MemoryRow {
    std::string scene;
    std::size_t voxels = 0;
    std::size_t values = 0;  // the Volume's voxels at their own width
    std::size_t cells = 0;   // the GradientVolume's compact cells
    std::size_t skip = 0;    // the skip grid's block ranges
    std::size_t preview = 0;  // the progressive preview's half-resolution level, where it has one
    std::size_t total() const { return values + cells + skip + preview; }
    double per_voxel(std::size_t bytes) const { return voxels ? double(bytes) / double(voxels) : 0.0; }
};

// Builds the scene's gradient volume and block ranges as a render would, and counts their bytes.
MemoryRow measure_memory(const BenchScene& b);

}  // namespace vs::bench
