// Loaders at the data's own width: mapped and read paths agree for every type and byte order;
// conversions leave notes; files replaced or truncated under a mapped volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "core/io/load_volume.h"
#include "core/io/loader_support.h"
#include "core/io/mapped_voxels.h"
#include "core/io/volume_info.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::Grid;
using test::TempDir;

const char* teem_type_name(ScalarType type) {
    switch (type) {
        case ScalarType::u8: return "uint8";
        case ScalarType::i8: return "int8";
        case ScalarType::u16: return "uint16";
        case ScalarType::i16: return "int16";
        case ScalarType::u32: return "uint32";
        case ScalarType::i32: return "int32";
        case ScalarType::f32: return "float";
        case ScalarType::f64: return "double";
    }
    return "";
}

bool is_signed(ScalarType type) {
    return type != ScalarType::u8 && type != ScalarType::u16 && type != ScalarType::u32;
}

// Types a map can hold as they are (core/README.md, Loading); the others are converted to f32.
bool is_storage_type(ScalarType type) {
    return type != ScalarType::u32 && type != ScalarType::i32 && type != ScalarType::f64;
}

// A hand-written NRRD header for `grid`; `pad_to` pads it with a comment so that the attached
// data starts at a multiple of pad_to plus `remainder` bytes.
std::string nrrd_header(const Grid& grid, ScalarType type, bool big_endian, const std::string& data_file,
                        std::size_t pad_to = 1, std::size_t remainder = 0) {
    std::string text = std::string("NRRD0004\ntype: ") + teem_type_name(type) + "\ndimension: 3\nsizes: " +
                       std::to_string(grid.nx) + " " + std::to_string(grid.ny) + " " + std::to_string(grid.nz) +
                       "\nendian: " + (big_endian ? "big" : "little") + "\nencoding: raw\n";
    if (!data_file.empty()) text += "data file: " + data_file + "\n";
    // "#" + padding + "\n" + the blank line that ends the header.
    std::string comment = "#";
    while ((text.size() + comment.size() + 2) % pad_to != remainder) comment += " ";
    return text + comment + "\n\n";
}

std::vector<unsigned char> with_header(const std::string& header, const std::vector<unsigned char>& data) {
    std::vector<unsigned char> bytes(header.begin(), header.end());
    bytes.insert(bytes.end(), data.begin(), data.end());
    return bytes;
}

LoadOptions read_not_mapped() {
    LoadOptions options;
    options.map_files = false;
    return options;
}

// Loads `path` mapped (where possible) and read; both must hold the grid at the storage type,
// the same voxels bit for bit, and the first must be mapped exactly when `expect_mapped`.
void expect_mapped_equals_read(const std::string& path, const Grid& grid, ScalarType type, double offset,
                               bool expect_mapped, LoadOptions options = {}) {
    SCOPED_TRACE(path + " as " + scalar_type_name(type));
    const VolumePtr mapped = load_volume(path, options);
    options.map_files = false;
    const VolumePtr read = load_volume(path, options);
    test::expect_grid(*mapped, grid, offset);
    test::expect_grid(*read, grid, offset);
    EXPECT_EQ(mapped->voxels().type(), storage_type_for(type));
    EXPECT_EQ(read->voxels().type(), storage_type_for(type));
    EXPECT_EQ(mapped->voxels().is_borrowed(), expect_mapped);
    EXPECT_EQ(io::mapped_file_of(*mapped) != nullptr, expect_mapped);
    EXPECT_FALSE(read->voxels().is_borrowed());
    EXPECT_EQ(mapped->voxels().to_floats(), read->voxels().to_floats());
    EXPECT_EQ(mapped->source_type(), type);
}

TEST(MappedLoaders, RawEveryTypeBothEndians) {
    TempDir dir;
    const Grid grid;
    for (const ScalarType type : test::all_scalar_types()) {
        for (const bool big : {false, true}) {
            const double offset = is_signed(type) ? -60.0 : 0.0;
            const std::string path = dir.file(std::string("v_") + scalar_type_name(type) + (big ? "_be" : "_le") + ".bin");
            test::write_file(path, test::encode_samples(grid.values(offset), type, big));
            LoadOptions options;
            RawLayout layout;
            layout.nx = grid.nx;
            layout.ny = grid.ny;
            layout.nz = grid.nz;
            layout.type = type;
            layout.big_endian = big;
            options.raw = layout;
            expect_mapped_equals_read(path, grid, type, offset,
                                      is_storage_type(type) && big == io::host_is_big_endian(), options);
        }
    }
}

TEST(MappedLoaders, NrrdEveryTypeBothEndiansAttachedAndDetached) {
    TempDir dir;
    const Grid grid;
    for (const ScalarType type : test::all_scalar_types()) {
        for (const bool big : {false, true}) {
            const double offset = is_signed(type) ? -60.0 : 0.0;
            const auto data = test::encode_samples(grid.values(offset), type, big);
            const std::string stem = dir.file(std::string("v_") + scalar_type_name(type) + (big ? "_be" : "_le"));
            const bool mappable = is_storage_type(type) && big == io::host_is_big_endian();
            // Attached, the data starting at a multiple of 8 bytes: mapped where the type allows.
            test::write_file(stem + ".nrrd", with_header(nrrd_header(grid, type, big, "", 8), data));
            expect_mapped_equals_read(stem + ".nrrd", grid, type, offset, mappable);
            // Attached at an odd offset: only single-byte data can be mapped there.
            test::write_file(stem + "_odd.nrrd", with_header(nrrd_header(grid, type, big, "", 8, 1), data));
            expect_mapped_equals_read(stem + "_odd.nrrd", grid, type, offset,
                                      mappable && scalar_type_size(type) == 1);
            // Detached header and data file.
            test::write_file(stem + ".raw", data);
            test::write_file(stem + ".nhdr", nrrd_header(grid, type, big, std::filesystem::path(stem + ".raw").filename()));
            expect_mapped_equals_read(stem + ".nhdr", grid, type, offset, mappable);
        }
    }
}

TEST(MappedLoaders, NrrdByteSkipsAndMinusOne) {
    TempDir dir;
    const Grid grid;
    const auto data = test::encode_samples(grid.values(), ScalarType::u16, false);
    std::vector<unsigned char> skipped(6 + data.size(), 0xEE);  // 6 bytes before the data: 2-byte aligned
    std::copy(data.begin(), data.end(), skipped.begin() + 6);
    test::write_file(dir.file("skip.raw"), skipped);
    std::string header = nrrd_header(grid, ScalarType::u16, false, "skip.raw");
    header.insert(header.size() - 1, "byte skip: 6\n");
    test::write_file(dir.file("skip.nhdr"), header);
    expect_mapped_equals_read(dir.file("skip.nhdr"), grid, ScalarType::u16, 0.0, !io::host_is_big_endian());
    // "byte skip: -1": the data is the file's last bytes.
    std::string tail_header = nrrd_header(grid, ScalarType::u16, false, "", 8);
    tail_header.insert(tail_header.size() - 1, "byte skip: -1\n");
    std::vector<unsigned char> tail(tail_header.size() + 10 + data.size(), 0xEE);
    std::copy(tail_header.begin(), tail_header.end(), tail.begin());
    std::copy(data.begin(), data.end(), tail.end() - std::ptrdiff_t(data.size()));
    test::write_file(dir.file("tail.nrrd"), tail);
    expect_mapped_equals_read(dir.file("tail.nrrd"), grid, ScalarType::u16, 0.0, !io::host_is_big_endian());
}

TEST(MappedLoaders, MetaImageUncompressedIsMapped) {
    TempDir dir;
    const Grid grid;
    const auto data = test::encode_samples(grid.values(), ScalarType::i16, false);
    test::write_file(dir.file("v.raw"), data);
    test::write_file(dir.file("v.mhd"), std::string("ObjectType = Image\nNDims = 3\nDimSize = 5 4 3\n"
                                                    "ElementType = MET_SHORT\nBinaryDataByteOrderMSB = False\n"
                                                    "ElementDataFile = v.raw\n"));
    expect_mapped_equals_read(dir.file("v.mhd"), grid, ScalarType::i16, 0.0, !io::host_is_big_endian());
}

TEST(MappedLoaders, ThinAndSingleVoxelVolumes) {
    TempDir dir;
    for (const Grid grid : {Grid{1, 1, 7}, Grid{1, 1, 1}, Grid{9, 1, 1}}) {
        const std::string path = dir.file("t_" + std::to_string(grid.nx) + "x" + std::to_string(grid.ny) + "x" +
                                          std::to_string(grid.nz) + "_uint16.raw");
        test::write_file(path, test::encode_samples(grid.values(), ScalarType::u16, false));
        expect_mapped_equals_read(path, grid, ScalarType::u16, 0.0, !io::host_is_big_endian());
    }
}

TEST(MappedLoaders, ConversionsToFloatLeaveANote) {
    TempDir dir;
    auto note_of = [](const Volume& v) {
        std::string all;
        for (const auto& n : v.notes()) all += n + "\n";
        return all;
    };
    // Small integers: converted exactly, and the note says so.
    const Grid grid;
    test::write_file(dir.file("small_5x4x3_int32.raw"), test::encode_samples(grid.values(-60), ScalarType::i32, false));
    const auto small = load_volume(dir.file("small_5x4x3_int32.raw"));
    test::expect_grid(*small, grid, -60);
    EXPECT_NE(note_of(*small).find("int32 voxels are held as float32"), std::string::npos) << note_of(*small);
    EXPECT_NE(note_of(*small).find("none changed"), std::string::npos) << note_of(*small);
    // Beyond 2^24 a uint32 rounds: the note counts the voxels.
    test::write_file(dir.file("big_2x1x1_uint32.raw"),
                     test::encode_samples({16777217.0, 5.0}, ScalarType::u32, false));
    const auto big = load_volume(dir.file("big_2x1x1_uint32.raw"));
    EXPECT_EQ(big->at(0, 0, 0), 16777216.0f);
    EXPECT_NE(note_of(*big).find("1 voxels lie beyond"), std::string::npos) << note_of(*big);
    // float64 always loses digits.
    test::write_file(dir.file("d_2x1x1_float64.raw"), test::encode_samples({0.1, 2.0}, ScalarType::f64, true));
    LoadOptions be;
    be.raw = parse_raw_layout("2,1,1:float64:be");
    const auto dbl = load_volume(dir.file("d_2x1x1_float64.raw"), be);
    EXPECT_EQ(dbl->voxels().type(), StorageType::f32);
    EXPECT_EQ(dbl->at(0, 0, 0), 0.1f);
    EXPECT_NE(note_of(*dbl).find("float64 voxels are held as float32"), std::string::npos) << note_of(*dbl);
    // Types stored as they are leave no such note.
    test::write_file(dir.file("u_5x4x3_uint16.raw"), test::encode_samples(grid.values(), ScalarType::u16, false));
    EXPECT_EQ(note_of(*load_volume(dir.file("u_5x4x3_uint16.raw"))).find("held as"), std::string::npos);
}

TEST(MappedLoaders, NonFiniteFloatsAreCopiedOutOfTheMap) {
    TempDir dir;
    std::vector<double> values(8, 3.0);
    values[2] = std::numeric_limits<double>::quiet_NaN();
    values[5] = std::numeric_limits<double>::infinity();
    values[7] = -2.0;
    test::write_file(dir.file("n_2x2x2_float32.raw"), test::encode_samples(values, ScalarType::f32, false));
    const auto volume = load_volume(dir.file("n_2x2x2_float32.raw"));
    EXPECT_FALSE(volume->voxels().is_borrowed()) << "a map with NaN/Inf cannot be fixed in place";
    EXPECT_EQ(volume->non_finite_count(), 2u);
    EXPECT_EQ(volume->at(0, 1, 0), -2.0f);  // replaced by the range minimum
    EXPECT_EQ(volume->at(1, 1, 1), -2.0f);
}

TEST(MappedLoaders, TruncatedDataIsRefusedBeforeMapping) {
    TempDir dir;
    const Grid grid;
    auto data = test::encode_samples(grid.values(), ScalarType::u16, false);
    data.resize(data.size() - 3);
    test::write_file(dir.file("short.raw"), data);
    test::write_file(dir.file("short.nhdr"), nrrd_header(grid, ScalarType::u16, false, "short.raw"));
    test::expect_load_error(dir.file("short.nhdr"), {"truncated data", "120 bytes", "117 bytes"});
    LoadOptions options;
    options.raw = parse_raw_layout("5,4,3:uint16");
    test::expect_load_error(dir.file("short.raw"), {"120 bytes", "117"}, options);
}

TEST(MappedLoaders, FileReplacedByRenameKeepsTheMappedVolume) {
    TempDir dir;
    const Grid grid;
    const std::string path = dir.file("r_5x4x3_uint8.raw");
    test::write_file(path, test::encode_samples(grid.values(), ScalarType::u8, false));
    const auto volume = load_volume(path);
    ASSERT_TRUE(volume->voxels().is_borrowed());
    EXPECT_FALSE(io::mapped_file_change(*volume));
    test::write_file(dir.file("new.raw"), std::vector<unsigned char>(grid.count(), 200));
    std::filesystem::rename(dir.file("new.raw"), path);
    test::expect_grid(*volume, grid);  // still the old inode's data
    const auto change = io::mapped_file_change(*volume);
    ASSERT_TRUE(change);
    EXPECT_NE(change->find("replaced"), std::string::npos) << *change;
    EXPECT_NE(change->find(path), std::string::npos) << *change;
}

// A volume mapped from a file that is then truncated in place: reads past the new end give
// zeros instead of SIGBUS, in this very process, and the volume's owner can tell.
TEST(MappedLoaders, FileTruncatedUnderAMappedVolumeReadsZeros) {
    TempDir dir;
    const Grid grid{64, 64, 8};  // 32 KB: several pages
    const std::string path = dir.file("s_64x64x8_uint8.raw");
    std::vector<unsigned char> bytes(grid.count(), 7);
    test::write_file(path, bytes);
    const auto volume = load_volume(path);
    ASSERT_TRUE(volume->voxels().is_borrowed());
    EXPECT_EQ(volume->at(63, 63, 7), 7.0f);
    std::filesystem::resize_file(path, 4096);
    EXPECT_EQ(volume->at(0, 0, 0), 7.0f);      // the first page is still the file's
    EXPECT_EQ(volume->at(63, 63, 7), 0.0f);    // past the new end: zero, not a crash
    const auto map = io::mapped_file_of(*volume);
    ASSERT_TRUE(map);
    EXPECT_TRUE(map->damaged());
    const auto change = io::mapped_file_change(*volume);
    ASSERT_TRUE(change);
    EXPECT_NE(change->find("shrank"), std::string::npos) << *change;
}

TEST(MappedLoaders, InfoSaysMappedOrReadAndTheResidentBytes) {
    TempDir dir;
    const Grid grid;
    const std::string path = dir.file("i_5x4x3_uint16.raw");
    test::write_file(path, test::encode_samples(grid.values(), ScalarType::u16, false));
    const std::string mapped = describe_volume(*load_volume(path));
    EXPECT_NE(mapped.find("storage:     uint16 voxels, mapped from " + path), std::string::npos) << mapped;
    // 60 voxels: the cells fit, so 2 + 8 bytes per voxel.
    EXPECT_NE(mapped.find("resident:    10 bytes per voxel"), std::string::npos) << mapped;
    const std::string read = describe_volume(*load_volume(path, read_not_mapped()));
    EXPECT_NE(read.find("storage:     uint16 voxels, read into memory"), std::string::npos) << read;
}

TEST(MappedLoaders, ResidentBytesFollowTheStorageAndTheCellRule) {
    const std::uint64_t plenty = std::uint64_t(64) << 30;
    EXPECT_EQ(io::resident_bytes_per_voxel(StorageType::u8, 1000, plenty), 1 + io::kCellBytesPerVoxel);
    EXPECT_EQ(io::resident_bytes_per_voxel(StorageType::f32, 1000, plenty), 4 + io::kCellBytesPerVoxel);
    // 1024^3 voxels would need 8 GiB of cells, beyond the 2 GiB the rule allows: the voxels alone.
    const std::uint64_t giga_voxels = std::uint64_t(1) << 30;
    EXPECT_EQ(io::resident_bytes_per_voxel(StorageType::u16, giga_voxels, plenty), 2u);
    EXPECT_EQ(io::resident_bytes_per_voxel(StorageType::u16, giga_voxels, std::nullopt), 2u);
}

}  // namespace
}  // namespace vs
