// Phantoms written to raw files slab by slab read back as the in-memory phantom, rounded to the type.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/io/load_volume.h"
#include "core/io/phantom_writer.h"
#include "io_test_helpers.h"

namespace vs::io {
namespace {

TEST(PhantomWriter, TheHeadWrittenAsUint16ReadsBackAsTheRoundedPhantom) {
    test::TempDir dir;
    const glm::ivec3 n(40, 36, 21);
    const std::string path = dir.file(phantom_raw_name("head", n, ScalarType::u16));
    EXPECT_EQ(std::filesystem::path(path).filename(), "head_40x36x21_uint16.raw");
    double last = 0.0;
    write_phantom_raw(phantom_field("head", n), n, ScalarType::u16, path, [&](double f) { last = f; });
    EXPECT_EQ(last, 1.0);
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
    const VolumePtr read = load_volume(path);
    const VolumePtr phantom = make_phantom("head", n, 0.0f);
    ASSERT_EQ(read->dims(), n);
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i)
                ASSERT_EQ(read->at(i, j, k), std::nearbyint(phantom->at(i, j, k))) << i << "," << j << "," << k;
}

TEST(PhantomWriter, FloatSamplesAreWrittenExactlyAndIntegersClampToTheirType) {
    test::TempDir dir;
    const glm::ivec3 n(9, 8, 7);
    const std::string f32 = dir.file(phantom_raw_name("marschner-lobb", n, ScalarType::f32));
    write_phantom_raw(phantom_field("marschner-lobb", n), n, ScalarType::f32, f32);
    const VolumePtr read = load_volume(f32), phantom = make_phantom("marschner-lobb", n, 0.0f);
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) ASSERT_EQ(read->at(i, j, k), phantom->at(i, j, k));
    const std::string u8 = dir.file(phantom_raw_name("uniform", n, ScalarType::u8));
    write_phantom_raw(phantom_field("uniform", n, 300.0f), n, ScalarType::u8, u8);
    EXPECT_EQ(load_volume(u8)->range(), (ValueRange{255.0f, 255.0f}));
}

TEST(PhantomWriter, BadRequestsAreRefusedAndLeaveNoFile) {
    test::TempDir dir;
    const std::string path = dir.file("x_2x2x2_float64.raw");
    EXPECT_THROW(write_phantom_raw(phantom_field("sphere", {2, 2, 2}), {2, 2, 2}, ScalarType::f64, path), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
    EXPECT_THROW(phantom_field("teapot", {2, 2, 2}), std::invalid_argument);
    const std::string cancelled = dir.file("sphere_4x4x4_uint8.raw");
    EXPECT_THROW(write_phantom_raw(phantom_field("sphere", {4, 4, 4}), {4, 4, 4}, ScalarType::u8, cancelled,
                                   [](double) { throw std::runtime_error("cancelled"); }),
                 std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(cancelled));
    EXPECT_FALSE(std::filesystem::exists(cancelled + ".partial"));
    EXPECT_THROW(write_phantom_raw(phantom_field("sphere", {4, 4, 4}), {4, 4, 4}, ScalarType::u8, dir.file("no/such/folder.raw")),
                 std::runtime_error);
}

}  // namespace
}  // namespace vs::io
