// describe_volume(): the --info text names dimensions, type, spacing, range, NaNs and histogram.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/loader_support.h"
#include "core/io/volume_info.h"

namespace vs {
namespace {

TEST(VolumeInfo, DescribesEveryFact) {
    std::vector<float> values(4 * 3 * 2);
    for (std::size_t n = 0; n < values.size(); ++n) values[n] = float(n);
    values[5] = std::nanf("");
    const Volume volume(4, 3, 2, {0.5, 1.0, 2.0}, values, ScalarType::i16, "tiny.nrrd");
    const std::string text = describe_volume(volume);
    for (const char* part : {"tiny.nrrd", "4 x 3 x 2", "24 voxels", "int16", "0.5, 1, 2",
                             "extent 1.5 x 2 x 2", "0 .. 23", "non-finite:  1 voxels", "p50=",
                             "16 bins"})
        EXPECT_NE(text.find(part), std::string::npos) << "missing \"" << part << "\" in:\n" << text;
    // Built from floats, the voxels are f32: 4 bytes, plus the 8 of the cells a tiny volume keeps.
    EXPECT_NE(text.find("storage:     float32 voxels, read into memory"), std::string::npos) << text;
    EXPECT_NE(text.find("resident:    12 bytes per voxel to render (4 for the voxels, 8 for the compact"), std::string::npos)
        << text;
}

TEST(VolumeInfo, HistogramBarShowsWhereValuesAre) {
    // All voxels but one at the minimum: the bar is full at the left, empty in the middle,
    // and marked (log scale) at the right.
    std::vector<float> values(1000, 0.0f);
    values.back() = 100.0f;
    const Volume volume(10, 10, 10, {1, 1, 1}, values, ScalarType::u8, "spike");
    const std::string text = describe_volume(volume);
    const auto start = text.find("histogram:   |") + 14;
    const std::string bar = text.substr(start, 16);
    EXPECT_EQ(bar[0], '@') << text;
    EXPECT_EQ(bar.substr(1, 14), std::string(14, ' ')) << text;
    EXPECT_NE(bar[15], ' ') << text;
    EXPECT_NE(text.find("p50=0 p75=0 p99=0\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace vs
