// Per-label statistics against the scan, checked against sums worked out by hand.
#include <gtest/gtest.h>

#include "core/labels/label_statistics.h"

namespace vs {
namespace {

// A 10x8x70 scan with value i + 10 j + 100 k, spacing 0.5 x 2 x 1.5 (1.5 mm^3 a voxel), and
// labels by slab: 1 where i < 3, 7 where i >= 3 and k < 20, 300 where i == 9 and k == 69, else 0.
struct Fixture {
    VolumePtr scan;
    LabelVolume map{{1, 1, 1}, VoxelStorage::allocate(StorageType::u8, 1), "x"};
    Fixture() {
        const glm::ivec3 n(10, 8, 70);
        std::vector<float> values;
        VoxelStorage labels = VoxelStorage::allocate(StorageType::u16, std::size_t(n.x * n.y * n.z));
        std::uint16_t* l = labels.mutable_as<std::uint16_t>();
        std::size_t at = 0;
        for (int k = 0; k < n.z; ++k)
            for (int j = 0; j < n.y; ++j)
                for (int i = 0; i < n.x; ++i, ++at) {
                    values.push_back(float(i + 10 * j + 100 * k));
                    l[at] = i < 3 ? 1 : k < 20 ? 7 : (i == 9 && k == 69) ? 300 : 0;
                }
        scan = std::make_shared<Volume>(n.x, n.y, n.z, glm::dvec3(0.5, 2.0, 1.5), values, ScalarType::f32, "scan");
        map = LabelVolume(n, labels, "slabs");
    }
};

TEST(LabelStatistics, CountsVolumesAndValuesPerLabel) {
    const Fixture f;
    const std::vector<LabelStatistics> stats = label_statistics(f.map, *f.scan);
    ASSERT_EQ(stats.size(), 3u);
    // Label 1: i in 0..2, all j, all k: 3*8*70 voxels; mean of i is 1, of j 3.5, of k 34.5.
    EXPECT_EQ(stats[0].value, 1);
    EXPECT_EQ(stats[0].voxels, 3u * 8u * 70u);
    EXPECT_DOUBLE_EQ(stats[0].volume_mm3, 3 * 8 * 70 * 1.5);
    EXPECT_NEAR(stats[0].mean, 1 + 35 + 3450, 1e-9);
    EXPECT_EQ(stats[0].min, 0.0);
    EXPECT_EQ(stats[0].max, 2 + 70 + 6900);
    // Label 7: i in 3..9, k in 0..19.
    EXPECT_EQ(stats[1].value, 7);
    EXPECT_EQ(stats[1].voxels, 7u * 8u * 20u);
    EXPECT_NEAR(stats[1].mean, 6 + 35 + 950, 1e-9);
    EXPECT_EQ(stats[1].min, 3.0);
    EXPECT_EQ(stats[1].max, 9 + 70 + 1900);
    // Label 300: one row of 8 voxels.
    EXPECT_EQ(stats[2].value, 300);
    EXPECT_EQ(stats[2].voxels, 8u);
    EXPECT_DOUBLE_EQ(stats[2].volume_mm3, 12.0);
    EXPECT_NEAR(stats[2].mean, 9 + 35 + 6900, 1e-9);
    EXPECT_EQ(stats[2].min, 9 + 6900);
    EXPECT_EQ(stats[2].max, 9 + 70 + 6900);
    // The slabs are fixed, so the sums are the same bits every time.
    const std::vector<LabelStatistics> again = label_statistics(f.map, *f.scan);
    for (std::size_t n = 0; n < stats.size(); ++n) EXPECT_EQ(again[n].mean, stats[n].mean);
}

TEST(LabelStatistics, MapOffTheScansGridIsRefused) {
    const Fixture f;
    const auto other = std::make_shared<Volume>(2, 2, 2, glm::dvec3(1.0), std::vector<float>(8, 0.0f), ScalarType::f32,
                                                "other");
    EXPECT_THROW(label_statistics(f.map, *other), std::invalid_argument);
}

}  // namespace
}  // namespace vs
