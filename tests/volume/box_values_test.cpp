// box_range and box_histogram: the range and bins of a box, and boxes that tile a grid adding up to the whole.
#include <gtest/gtest.h>

#include "core/io/phantoms.h"
#include "core/volume/box_values.h"
#include "core/volume/grid_split.h"
#include "core/volume/value_stats.h"

namespace vs {
namespace {

TEST(BoxValues, RangeOfABoxIsTheRangeOfItsVoxels) {
    // Value = i + 10 j + 100 k: the box [2,5) x [1,3) x [0,2) spans 12 .. 4 + 20 + 100.
    std::vector<float> v;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 6; ++i) v.push_back(float(i + 10 * j + 100 * k));
    const Volume volume(6, 4, 4, glm::dvec3(1.0), v, ScalarType::f32, "ramp");
    const ValueRange r = box_range(volume, GridBox{{2, 1, 0}, {5, 3, 2}});
    EXPECT_EQ(r.min, 12.0f);
    EXPECT_EQ(r.max, 124.0f);
    EXPECT_THROW(box_range(volume, GridBox{{0, 0, 0}, {7, 4, 4}}), std::invalid_argument);
    EXPECT_THROW(box_range(volume, GridBox{{1, 1, 1}, {1, 2, 2}}), std::invalid_argument);
}

TEST(BoxValues, WholeBoxHistogramIsTheVolumesAndOwnedBoxesAddUp) {
    for (const char* name : {"head", "marschner-lobb"}) {  // 16-bit integers, floats
        const VolumePtr whole = make_phantom(name, {37, 30, 23}, 0.0f);
        const GridBox all{{0, 0, 0}, whole->dims()};
        EXPECT_EQ(box_histogram(*whole, all, whole->range(), kStatsBins), whole->histogram(kStatsBins)) << name;
        // Voxel boxes of a split into 3 along x (the parts' owned voxels) add up to the whole.
        std::vector<std::uint64_t> sum(kStatsBins, 0);
        for (const auto& [lo, hi] : {std::pair{0, 12}, std::pair{12, 25}, std::pair{25, 37}}) {
            const auto part = box_histogram(*whole, GridBox{{lo, 0, 0}, {hi, 30, 23}}, whole->range(), kStatsBins);
            for (std::size_t b = 0; b < sum.size(); ++b) sum[b] += part[b];
        }
        EXPECT_EQ(sum, whole->histogram(kStatsBins)) << name;
    }
}

}  // namespace
}  // namespace vs
