// Raw volumes: the Open SciVis file-name convention, explicit layouts, and their bad inputs.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::Grid;

TEST(RawLayout, ParsesFullLayout) {
    const RawLayout layout = parse_raw_layout("256,256,113:uint16:be:1,1,2");
    EXPECT_EQ(layout.nx, 256);
    EXPECT_EQ(layout.ny, 256);
    EXPECT_EQ(layout.nz, 113);
    EXPECT_EQ(layout.type, ScalarType::u16);
    EXPECT_TRUE(layout.big_endian);
    EXPECT_EQ(layout.spacing, glm::dvec3(1, 1, 2));
}

TEST(RawLayout, DefaultsToLittleEndianUnitSpacing) {
    const RawLayout layout = parse_raw_layout("4,5,6:float32");
    EXPECT_EQ(layout.type, ScalarType::f32);
    EXPECT_FALSE(layout.big_endian);
    EXPECT_EQ(layout.spacing, glm::dvec3(1, 1, 1));
}

TEST(RawLayout, RejectsMalformedText) {
    const std::pair<const char*, const char*> cases[] = {
        {"256,256:uint8", "three"},          {"256,256,0:uint8", "positive"},
        {"a,2,3:uint8", "\"a\""},            {"2,2,2:uint7", "unknown type \"uint7\""},
        {"2,2,2:uint8:xe", "le or be"},      {"2,2,2:uint8:le:1,0,1", "spacing \"0\""},
        {"2,2,2", "fields"},                 {"99999999999,2,2:uint8", "99999999999"},
    };
    for (const auto& [text, part] : cases) {
        try {
            parse_raw_layout(text);
            ADD_FAILURE() << text << " parsed";
        } catch (const VolumeLoadError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    }
}

TEST(RawByName, RoundTripsEveryType) {
    test::TempDir dir;
    const Grid grid;
    for (ScalarType type : test::all_scalar_types()) {
        const double offset = (type == ScalarType::i8 || type == ScalarType::i16 ||
                               type == ScalarType::i32 || type == ScalarType::f32 ||
                               type == ScalarType::f64) ? -60.0 : 0.0;
        const std::string path = dir.file(std::string("grid_5x4x3_") + scalar_type_name(type) + ".raw");
        test::write_file(path, test::encode_samples(grid.values(offset), type, false));
        const VolumePtr volume = load_volume(path);
        EXPECT_EQ(volume->source_type(), type);
        EXPECT_EQ(volume->spacing(), glm::dvec3(1, 1, 1));
        test::expect_grid(*volume, grid, offset);
    }
}

TEST(RawLayoutFile, ReadsBigEndianWithSpacing) {
    test::TempDir dir;
    const Grid grid;
    const std::string path = dir.file("anything.bin");
    test::write_file(path, test::encode_samples(grid.values(1000.0), ScalarType::u16, true));
    LoadOptions options;
    options.raw = parse_raw_layout("5,4,3:uint16:be:0.5,0.5,2");
    const VolumePtr volume = load_volume(path, options);
    EXPECT_EQ(volume->spacing(), glm::dvec3(0.5, 0.5, 2));
    test::expect_grid(*volume, grid, 1000.0);
}

TEST(RawLayoutFile, SkipsHeaderBytes) {
    test::TempDir dir;
    const Grid grid;
    auto bytes = test::encode_samples(grid.values(), ScalarType::f32, false);
    bytes.insert(bytes.begin(), 16, 0xAB);
    const std::string path = dir.file("with_header.dat");
    test::write_file(path, bytes);
    LoadOptions options;
    options.raw = parse_raw_layout("5,4,3:float32");
    options.raw->header_bytes = 16;
    test::expect_grid(*load_volume(path, options), grid);
}

TEST(RawByName, ReadsSharedSmallVolumes) {
    const std::filesystem::path folder = std::filesystem::path(VSEEDS_SHARED_DATA) / "small";
    const std::string tooth = (folder / "tooth_103x94x161_uint8.raw").string();
    if (!std::filesystem::exists(tooth)) GTEST_SKIP() << tooth << " is absent (shared data not installed)";
    const VolumePtr volume = load_volume(tooth);
    EXPECT_EQ(volume->dims(), glm::ivec3(103, 94, 161));
    EXPECT_EQ(volume->source_type(), ScalarType::u8);
    EXPECT_GT(volume->range().max, volume->range().min);
    for (const char* name : {"bucky_32x32x32_uint8.raw", "neghip_64x64x64_uint8.raw",
                             "nucleon_41x41x41_uint8.raw"}) {
        const std::string path = (folder / name).string();
        if (std::filesystem::exists(path)) {
            EXPECT_GT(load_volume(path)->voxel_count(), 0u) << name;
        }
    }
}

TEST(RawBadInput, SizeDisagreesWithName) {
    test::TempDir dir;
    const std::string path = dir.file("short_5x4x3_uint16.raw");
    test::write_file(path, std::vector<unsigned char>(100, 0));
    test::expect_load_error(path, {"sizes disagree", "needs 120 bytes", "holds 100"});
}

TEST(RawBadInput, NameWithoutLayout) {
    test::TempDir dir;
    const std::string path = dir.file("volume.raw");
    test::write_file(path, std::vector<unsigned char>(8, 0));
    test::expect_load_error(path, {"name_XxYxZ_type.raw"});
}

TEST(RawBadInput, UnknownTypeInName) {
    test::TempDir dir;
    const std::string path = dir.file("v_2x2x2_complex64.raw");
    test::write_file(path, std::vector<unsigned char>(8, 0));
    test::expect_load_error(path, {"unknown type \"complex64\""});
}

TEST(RawBadInput, OverflowingAndZeroDimensions) {
    test::TempDir dir;
    const std::string huge = dir.file("v_2147483648x2147483648x2147483648_uint8.raw");
    test::write_file(huge, std::vector<unsigned char>(8, 0));
    test::expect_load_error(huge, {"exceed the limit"});
    const std::string zero = dir.file("v_0x2x2_uint8.raw");
    test::write_file(zero, std::vector<unsigned char>(8, 0));
    test::expect_load_error(zero, {"must all be positive"});
    const std::string too_many = dir.file("v_65536x65536x8_uint8.raw");  // 2^35 voxels
    test::write_file(too_many, std::vector<unsigned char>(8, 0));
    test::expect_load_error(too_many, {"exceed the limit"});
}

TEST(RawBadInput, ExplicitLayoutDisagreesWithFile) {
    test::TempDir dir;
    const std::string path = dir.file("data.bin");
    test::write_file(path, std::vector<unsigned char>(64, 0));
    LoadOptions options;
    options.raw = parse_raw_layout("4,4,4:uint16");
    test::expect_load_error(path, {"sizes disagree", "needs 128 bytes"}, options);
}


// Finite doubles beyond float's range are said to be that, not counted as NaN/Inf voxels.
TEST(RawBadInput, DoublesBeyondFloatRange) {
    test::TempDir dir;
    for (double big : {1e300, -1e300, 4e38}) {
        const std::string path = dir.file("big_2x2x2_float64.raw");
        test::write_file(path, test::encode_samples({0, 1, 2, big, 4, 5, 6, 7}, ScalarType::f64, false));
        test::expect_load_error(path, {"big_2x2x2_float64.raw", "voxel 3", "beyond the float range"});
    }
}

}  // namespace
}  // namespace vs
