// Building the bricked copy of the voxels: each brick's (B + 3)^3 elements copied row by row, clamped to the edge outside the volume.
#include "voxel_bricks.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "core/util/parallel_for.h"

namespace vs {

glm::ivec3 VoxelBricks::brick_counts(glm::ivec3 dims) {
    return (glm::max(dims, glm::ivec3(1)) + (kBrick - 1)) >> kShift;
}

std::size_t VoxelBricks::element_count(glm::ivec3 dims) {
    const glm::ivec3 b = brick_counts(dims);
    return std::size_t(b.x) * std::size_t(b.y) * std::size_t(b.z) * kBrickElements;
}

namespace {

// Brick (bx, by, bz) of the linear voxels `src` into `out`: rows of kSide elements, the
// voxel coordinates clamped to the volume (one memcpy per row where no clamping is needed).
template <class T>
void fill_brick(const T* src, glm::ivec3 n, glm::ivec3 b, T* out) {
    constexpr int side = VoxelBricks::kSide;
    const glm::ivec3 first = b * VoxelBricks::kBrick - 1;
    const bool whole_rows = first.x >= 0 && first.x + side <= n.x;
    for (int z = 0; z < side; ++z) {
        const std::size_t sz = std::size_t(std::clamp(first.z + z, 0, n.z - 1)) * std::size_t(n.y);
        for (int y = 0; y < side; ++y, out += side) {
            const T* row = src + (sz + std::size_t(std::clamp(first.y + y, 0, n.y - 1))) * std::size_t(n.x);
            if (whole_rows) {
                std::memcpy(out, row + first.x, side * sizeof(T));
            } else {
                for (int x = 0; x < side; ++x) out[x] = row[std::clamp(first.x + x, 0, n.x - 1)];
            }
        }
    }
}

}  // namespace

void VoxelBricks::fill(const VoxelStorage& voxels, glm::ivec3 dims, void* out, const BrickBuildControl& control) {
    if (glm::any(glm::lessThan(dims, glm::ivec3(1))) ||
        voxels.count() != std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z))
        throw std::invalid_argument("VoxelBricks: the voxels do not match the dimensions " + std::to_string(dims.x) +
                                    "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z));
    const glm::ivec3 counts = brick_counts(dims);
    const int per_layer = counts.x * counts.y;
    voxels.visit([&](const auto* src) {
        using T = std::remove_cv_t<std::remove_pointer_t<decltype(src)>>;
        T* bricks = static_cast<T*>(out);
        // One layer of bricks (constant bz) at a time, in parallel within it: progress and the
        // cancel check run here, on the calling thread, between layers.
        for (int bz = 0; bz < counts.z; ++bz) {
            if (control.cancel && control.cancel->cancelled()) throw RenderCancelled{};
            parallel_for(0, per_layer, [&](int i) {
                const glm::ivec3 b(i % counts.x, i / counts.x, bz);
                fill_brick(src, dims, b, bricks + (std::size_t(bz) * per_layer + std::size_t(i)) * kBrickElements);
            });
            if (control.progress) control.progress(double(bz + 1) / counts.z);
        }
    });
}

// Both in a VoxelStorage, which already keeps memory owned (huge pages) or borrowed.
VoxelBricks VoxelBricks::build(const VoxelStorage& voxels, glm::ivec3 dims, const BrickBuildControl& control) {
    VoxelStorage storage = VoxelStorage::allocate(voxels.type(), element_count(dims));
    fill(voxels, dims, storage.mutable_data(), control);
    return VoxelBricks(std::move(storage), dims);
}

VoxelBricks VoxelBricks::borrowed(StorageType type, glm::ivec3 dims, const void* data, std::shared_ptr<const void> owner) {
    return VoxelBricks(VoxelStorage::borrowed(type, data, element_count(dims), std::move(owner)), dims);
}

}  // namespace vs
