// A tiny TIFF claiming a huge image is refused at once, before anything is allocated.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

// A 600-byte little-endian baseline TIFF whose one strip claims `width` x `height` 8-bit pixels.
std::vector<unsigned char> lying_tiff(std::uint32_t width, std::uint32_t height, std::uint16_t compression) {
    std::vector<unsigned char> out = {'I', 'I', 42, 0, 8, 0, 0, 0};
    auto put = [&](std::uint64_t v, int bytes) {
        for (int i = 0; i < bytes; ++i) out.push_back((unsigned char)(v >> (8 * i)));
    };
    const std::uint32_t data = 8 + 2 + 9 * 12 + 4;
    const struct { std::uint16_t tag, type; std::uint32_t value; } entries[] = {
        {256, 4, width}, {257, 4, height}, {258, 3, 8}, {259, 3, compression}, {262, 3, 1},
        {273, 4, data}, {277, 3, 1}, {278, 4, height}, {279, 4, std::uint32_t(std::uint64_t(width) * height)}};
    put(9, 2);
    for (const auto& e : entries) {
        put(e.tag, 2);
        put(e.type, 2);
        put(1, 4);
        put(e.value, 4);
    }
    put(0, 4);
    out.resize(600, 7);
    return out;
}

TEST(ImageStackBadInput, ATinyTiffClaimingAHugeImageIsRefusedAtOnce) {
    test::TempDir dir;
    for (const std::uint16_t compression : {1, 8}) {
        const std::string path = dir.file("liar.tif");
        test::write_file(path, lying_tiff(65535, 65535, compression));
        const auto start = std::chrono::steady_clock::now();
        test::expect_load_error(path, {"liar.tif", "65535x65535", "600 bytes"});
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    }
}

TEST(ImageStackBadInput, ASmallTiffWithinItsFileStillLoads) {
    test::TempDir dir;
    const std::string path = dir.file("small.tif");
    test::write_file(path, lying_tiff(16, 16, 1));
    EXPECT_EQ(load_volume(path)->dims(), glm::ivec3(16, 16, 1));
}

}  // namespace
}  // namespace vs
