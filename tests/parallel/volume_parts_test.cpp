// owned_voxels tiles the grid's voxels exactly once.
#include <gtest/gtest.h>

#include <vector>

#include "core/io/phantoms.h"
#include "core/parallel/volume_parts.h"

namespace vs {
namespace {

TEST(OwnedVoxels, EveryVoxelOfTheGridIsOwnedByExactlyOnePart) {
    const glm::ivec3 dims{13, 7, 9};
    const VolumePtr whole = make_phantom("head", dims, 0.0f);
    for (int parts = 1; parts <= 6; ++parts) {
        const GridSplit split = split_grid(dims, parts);
        std::vector<int> owners(std::size_t(dims.x * dims.y * dims.z), 0);
        for (int p = 0; p < parts; ++p) {
            const VolumePtr part = extract_part(*whole, split, p, 3);
            const GridBox box = owned_voxels(*part->part());
            const glm::ivec3 lo = part->part()->held.lo;
            for (int k = box.lo.z; k < box.hi.z; ++k)
                for (int j = box.lo.y; j < box.hi.y; ++j)
                    for (int i = box.lo.x; i < box.hi.x; ++i) {
                        const glm::ivec3 q = lo + glm::ivec3(i, j, k);
                        // Owned voxels are the ones whose centres the part owns.
                        ASSERT_TRUE(part->part()->owns(glm::dvec3(q))) << parts << " parts, part " << p;
                        owners[std::size_t(whole->index(q.x, q.y, q.z))]++;
                    }
        }
        for (int count : owners) ASSERT_EQ(count, 1) << parts << " parts";
    }
}

}  // namespace
}  // namespace vs
