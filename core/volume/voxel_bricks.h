// A bricked copy of a volume's voxels for the on-the-fly gradient fetch: bricks of B^3 cell origins with a 1-before, 2-after apron.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include <glm/vec3.hpp>

#include "core/util/cancel.h"
#include "core/volume/voxel_storage.h"

namespace vs {

// What a brick build reports and obeys: progress(fraction) on the calling thread between
// slabs of bricks; a cancelled token stops the build with RenderCancelled.
struct BrickBuildControl {
    std::function<void(double)> progress;
    const CancelToken* cancel = nullptr;
};

// The voxels regrouped into bricks (core/README.md, Volumes): brick b holds the cell origins
// b * B .. b * B + B - 1 along each axis plus an apron of 1 voxel before and 2 after, so the
// whole 4^3 neighbourhood central_on_the_fly_sse reads for any cell whose origin lies in the
// brick is in the brick's (B + 3)^3 elements, at the data's own type. Apron voxels outside the
// volume repeat the edge voxel (clamp-to-edge); only interior cells read bricks, and never
// those. Bricks follow one another in row-major brick order (x fastest). A derived copy like
// the gradient cells: the Volume keeps its linear VoxelStorage for everything else.
class VoxelBricks {
public:
    static constexpr int kShift = 5;  // B = 32: see core/README.md, Volumes, for the measurement
    static constexpr int kBrick = 1 << kShift;
    static constexpr int kSide = kBrick + 3;  // elements per brick row
    static constexpr std::ptrdiff_t kRow = kSide, kSlice = std::ptrdiff_t(kSide) * kSide;
    static constexpr std::size_t kBrickElements = std::size_t(kSide) * kSide * kSide;

    // The number of bricks along each axis, and the elements all of them hold, for `dims`.
    static glm::ivec3 brick_counts(glm::ivec3 dims);
    static std::size_t element_count(glm::ivec3 dims);

    VoxelBricks() = default;
    // In memory we own (huge pages), built in parallel over bricks from the linear voxels.
    static VoxelBricks build(const VoxelStorage& voxels, glm::ivec3 dims, const BrickBuildControl& control = {});
    // Writes the bricks of `voxels` into `out`, element_count(dims) elements of voxels.type()
    // (a cache file's map, say).
    static void fill(const VoxelStorage& voxels, glm::ivec3 dims, void* out, const BrickBuildControl& control = {});
    // Bricks someone else keeps (a cache file map), alive as long as `owner` is.
    static VoxelBricks borrowed(StorageType type, glm::ivec3 dims, const void* data, std::shared_ptr<const void> owner);

    bool empty() const { return storage_.data() == nullptr; }
    StorageType type() const { return storage_.type(); }
    glm::ivec3 dims() const { return dims_; }
    const void* data() const { return storage_.data(); }
    std::size_t bytes() const { return storage_.bytes(); }
    // True when the bricks live in a file map rather than in memory we own.
    bool is_borrowed() const { return storage_.is_borrowed(); }

    // The element index of voxel i (0 <= i < dims) in the brick holding cell origin i; its
    // neighbours are kRow and kSlice away (up to 1 before and 2 after along each axis).
    std::size_t offset(glm::ivec3 i) const {
        const int bx = i.x >> kShift, by = i.y >> kShift, bz = i.z >> kShift;
        const std::size_t brick = (std::size_t(bz) * bricks_.y + by) * bricks_.x + bx;
        const int lx = (i.x & (kBrick - 1)) + 1, ly = (i.y & (kBrick - 1)) + 1, lz = (i.z & (kBrick - 1)) + 1;
        return brick * kBrickElements + std::size_t(lz * kSide + ly) * kSide + std::size_t(lx);
    }

private:
    VoxelBricks(VoxelStorage storage, glm::ivec3 dims)
        : storage_(std::move(storage)), dims_(dims), bricks_(brick_counts(dims)) {}
    VoxelStorage storage_;  // the bricks' elements: owned (huge pages) or in a cache file's map
    glm::ivec3 dims_{0}, bricks_{0};
};

}  // namespace vs
