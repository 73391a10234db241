// owned_voxels tiles the grid's voxels exactly once; parts_front_to_back orders the parts as the camera sees them.
#include <gtest/gtest.h>

#include <vector>

#include "core/io/phantoms.h"
#include "core/parallel/volume_parts.h"
#include "core/view/camera.h"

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

TEST(PartsFrontToBack, FollowsTheViewDirectionAcrossTheGrid) {
    // Two parts split along x (the longest axis): looking along +x, the low part is in front.
    const glm::ivec3 dims{40, 10, 10};
    const GridSplit split = split_grid(dims, 2);
    ASSERT_EQ(split.nodes.size(), 1u);
    ASSERT_EQ(split.nodes[0].axis, 0);
    Scene scene;
    scene.camera.eye_dir = {-1.0, 0.0, 0.0};  // viewer at -x, looking along +x
    scene.camera.up = {0.0, 0.0, 1.0};
    const glm::dvec3 spacing{1.0, 2.0, 2.0};
    EXPECT_EQ(parts_front_to_back(scene, split, spacing, PhysicalSpace{}), (std::vector<int>{0, 1}));
    scene.camera.eye_dir = {1.0, 0.0, 0.0};
    EXPECT_EQ(parts_front_to_back(scene, split, spacing, PhysicalSpace{}), (std::vector<int>{1, 0}));
    // A grid whose i axis points to world -x: the same world view sees the parts the other way.
    PhysicalSpace flipped;
    flipped.directions[0] = {-1.0, 0.0, 0.0};
    EXPECT_EQ(parts_front_to_back(scene, split, spacing, flipped), (std::vector<int>{0, 1}));
    // Perspective with the eye inside the high part, looking back toward -x: the high part first.
    scene.camera.projection = Projection::perspective;
    scene.camera.target = glm::dvec3{10.0, 9.0, 9.0};
    scene.camera.distance = 25.0;  // eye at x = 35: inside part 1 (x >= 20)
    EXPECT_EQ(parts_front_to_back(scene, split, spacing, PhysicalSpace{}), (std::vector<int>{1, 0}));
}

TEST(WorldBox, OfDimsAndSpaceEqualsTheVolumes) {
    const VolumePtr v = make_phantom("head", {20, 1, 9}, 0.0f);
    const Box a = world_box(*v), b = world_box(v->dims(), v->spacing(), v->physical_space());
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
    EXPECT_LT(a.lo.y, 0.0);  // a single-voxel axis is widened
}

}  // namespace
}  // namespace vs
