// A 512^3 uint16 raw file mapped and rendered end to end (CTest label "big": sanitizer runs skip it).
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <fstream>
#include <vector>

#include "core/io/load_volume.h"
#include "core/io/mapped_voxels.h"
#include "io_test_helpers.h"
#include "test_support.h"

namespace vs {
namespace {

constexpr int kN = 512;
constexpr int kRadius = 200;

// A ball of value 1000 + (i % 16) inside radius kRadius around the centre, (i + j + k) % 64
// outside it: every value and the range are known without the loader.
std::uint16_t expected_value(int i, int j, int k) {
    const int c = kN / 2;
    const int d2 = (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c);
    return d2 <= kRadius * kRadius ? std::uint16_t(1000 + i % 16) : std::uint16_t((i + j + k) % 64);
}

void write_ball(const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    std::vector<std::uint16_t> slice(std::size_t(kN) * kN);
    for (int k = 0; k < kN; ++k) {
        for (int j = 0; j < kN; ++j)
            for (int i = 0; i < kN; ++i) slice[std::size_t(j) * kN + std::size_t(i)] = expected_value(i, j, k);
        out.write(reinterpret_cast<const char*>(slice.data()), std::streamsize(slice.size() * 2));
    }
    ASSERT_TRUE(out.good()) << "cannot write " << path << " (256 MiB in the temp folder)";
}

TEST(BigMappedVolume, Uint16At512CubedMapsAndRenders) {
    if (std::endian::native != std::endian::little) GTEST_SKIP() << "the file is little endian: a big-endian host reads it";
    test::TempDir dir;
    const std::string path = dir.file("ball_512x512x512_uint16.raw");
    write_ball(path);
    const VolumePtr volume = load_volume(path);
    ASSERT_TRUE(volume->voxels().is_borrowed()) << "a native uint16 raw file is mapped";
    EXPECT_EQ(volume->voxels().type(), StorageType::u16);
    EXPECT_EQ(volume->voxel_count(), std::size_t(kN) * kN * kN);
    const auto map = io::mapped_file_of(*volume);
    ASSERT_TRUE(map);
    EXPECT_EQ(map->size(), std::size_t(kN) * kN * kN * 2);
    for (const auto& [i, j, k] : {std::array{0, 0, 0}, std::array{511, 511, 511}, std::array{256, 256, 256},
                                  std::array{300, 200, 100}, std::array{17, 400, 480}})
        EXPECT_EQ(volume->at(i, j, k), float(expected_value(i, j, k))) << i << "," << j << "," << k;
    EXPECT_EQ(volume->range().min, 0.0f);
    EXPECT_EQ(volume->range().max, 1015.0f);

    // The ball is opaque, the rest transparent: the centre pixel is white, the corners black.
    Scene scene = testing::ambient_scene(64, 64);
    scene.opacity_map.explicit_points() = {{0, 0}, {999, 0}, {1000, 0.5}, {2000, 0.5}};
    const Image image = render_once(scene, volume).image;
    ASSERT_TRUE(testing::finite_pixels(image));
    EXPECT_GT(image.at(32, 32).x, 0.95f);
    EXPECT_LT(image.at(0, 0).x, 0.02f);
    EXPECT_LT(image.at(63, 63).x, 0.02f);
    EXPECT_FALSE(io::mapped_file_change(*volume));
}

}  // namespace
}  // namespace vs
