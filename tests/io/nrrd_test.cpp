// NRRD: round trips through teem's own writer (all types, raw/gzip, both endians, attached and
// detached), spacing from "spacings" and "space directions", CThead, and bad headers/data.
#include <gtest/gtest.h>
#include <teem/nrrd.h>

#include <filesystem>

#include "core/io/load_volume.h"
#include "format_writer_helpers.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::Grid;
using test::offset_for;
using test::save_with_teem;

TEST(NrrdRoundTrip, EveryTypeEncodingAndEndianness) {
    test::TempDir dir;
    const Grid grid;
    for (ScalarType type : test::all_scalar_types()) {
        for (const NrrdEncoding* encoding : {nrrdEncodingRaw, nrrdEncodingGzip}) {
            for (int endian : {airEndianLittle, airEndianBig}) {
                for (const char* ext : {".nrrd", ".nhdr"}) {
                    const std::string path = dir.file(std::string(scalar_type_name(type)) + "_" +
                                                      encoding->name + "_" + std::to_string(endian) + ext);
                    SCOPED_TRACE(path);
                    save_with_teem(path, grid, type, offset_for(type), {encoding, endian});
                    const VolumePtr volume = load_volume(path);
                    EXPECT_EQ(volume->source_type(), type);
                    EXPECT_EQ(volume->spacing(), glm::dvec3(0.5, 1.5, 2.5));
                    test::expect_grid(*volume, grid, offset_for(type));
                }
            }
        }
    }
}

TEST(NrrdRoundTrip, SpacingFromSpaceDirectionNorms) {
    test::TempDir dir;
    const Grid grid;
    const std::string path = dir.file("oblique.nrrd");
    save_with_teem(path, grid, ScalarType::i16, -5, {nrrdEncodingRaw, airEndianLittle, true});
    const VolumePtr volume = load_volume(path);
    EXPECT_NEAR(volume->spacing().x, 0.5, 1e-12);
    EXPECT_NEAR(volume->spacing().y, 1.5, 1e-12);
    EXPECT_NEAR(volume->spacing().z, 2.5, 1e-12);
    test::expect_grid(*volume, grid, -5);
}

TEST(NrrdRealData, CTheadMatchesTeemsOwnReading) {
    const std::string path = std::string(VSEEDS_SHARED_DATA) + "/cthead/CThead.nhdr";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (shared data not installed)";
    const VolumePtr volume = load_volume(path);
    EXPECT_EQ(volume->dims(), glm::ivec3(256, 256, 113));
    EXPECT_EQ(volume->source_type(), ScalarType::u16);
    EXPECT_EQ(volume->spacing(), glm::dvec3(1, 1, 2));
    EXPECT_EQ(volume->range().min, 0.0f);
    EXPECT_EQ(volume->range().max, 3272.0f);
    Nrrd* nrrd = nrrdNew();
    ASSERT_EQ(nrrdLoad(nrrd, path.c_str(), nullptr), 0);
    const auto* teem_values = static_cast<const unsigned short*>(nrrd->data);
    for (std::size_t n = 0; n < volume->voxel_count(); n += 997)
        ASSERT_EQ(volume->voxels().at(n), float(teem_values[n])) << "voxel " << n;
    nrrdNuke(nrrd);
}

// A header with the given fields and `data` appended after the blank line.
std::string attached_nrrd(const std::string& fields, const std::string& data = "") {
    return "NRRD0004\n" + fields + "\n" + data;
}

TEST(NrrdBadInput, TruncatedRawData) {
    test::TempDir dir;
    const std::string path = dir.file("short.nrrd");
    test::write_file(path, attached_nrrd("type: uint16\ndimension: 3\nsizes: 4 4 4\nendian: little\nencoding: raw\n",
                                         std::string(20, 'x')));
    test::expect_load_error(path, {"truncated"});
}

TEST(NrrdBadInput, HugeSizesAreRefusedBeforeAllocating) {
    test::TempDir dir;
    const std::string per_axis = dir.file("huge.nrrd");
    test::write_file(per_axis, attached_nrrd(
        "type: float\ndimension: 3\nsizes: 2147483648 2 16\nendian: little\nencoding: raw\n", "xx"));
    test::expect_load_error(per_axis, {"exceed the limit"});
    // 2^93 elements: teem's own overflow check answers first.
    const std::string product = dir.file("product.nrrd");
    test::write_file(product, attached_nrrd(
        "type: float\ndimension: 3\nsizes: 2147483648 2147483648 2147483648\nendian: little\nencoding: raw\n", "xx"));
    test::expect_load_error(product, {"too large"});
    // Within the voxel limit and this machine's memory, but a tiny gzip stream cannot hold 2 GiB.
    const std::string gz = dir.file("bomb.nrrd");
    test::write_file(gz, attached_nrrd("type: float\ndimension: 3\nsizes: 512 1024 1024\nendian: little\nencoding: gzip\n",
                                       std::string(100, 'x')));
    test::expect_load_error(gz, {"truncated", "2147483648 bytes"});
}

TEST(NrrdBadInput, ZeroSize) {
    test::TempDir dir;
    const std::string path = dir.file("zero.nrrd");
    test::write_file(path, attached_nrrd("type: uint8\ndimension: 3\nsizes: 4 0 4\nencoding: raw\n"));
    test::expect_load_error(path, {"NRRD header"});
}

TEST(NrrdBadInput, UnknownTypeAndEncoding) {
    test::TempDir dir;
    const std::string type = dir.file("type.nrrd");
    test::write_file(type, attached_nrrd("type: quaternion\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n",
                                         std::string(8, 'x')));
    test::expect_load_error(type, {"cannot read NRRD header", "type"});
    const std::string encoding = dir.file("encoding.nrrd");
    test::write_file(encoding, attached_nrrd("type: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: zstd\n",
                                             std::string(8, 'x')));
    test::expect_load_error(encoding, {"cannot read NRRD header", "encoding"});
    const std::string int64 = dir.file("int64.nrrd");
    test::write_file(int64, attached_nrrd("type: int64\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n",
                                          std::string(64, 'x')));
    test::expect_load_error(int64, {"unsupported NRRD type"});
}

TEST(NrrdBadInput, MissingDetachedDataFile) {
    test::TempDir dir;
    const std::string path = dir.file("detached.nhdr");
    test::write_file(path, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                           "data file: nowhere.raw\n");
    test::expect_load_error(path, {"nowhere.raw"});
}

// A detached data file that is the header itself (by name, by ./name, through a link, or in a
// list) is refused: the header's text would be read as voxels.
TEST(NrrdBadInput, ADataFileNamingTheHeaderItselfIsRefused) {
    test::TempDir dir;
    test::write_file(dir.file("d1.raw"), std::vector<unsigned char>(16, 1));
    std::filesystem::create_symlink("self3.nhdr", dir.file("link.nhdr"));
    const std::pair<const char*, const char*> cases[] = {
        {"self1.nhdr", "data file: self1.nhdr\n"},
        {"self2.nhdr", "data file: ./self2.nhdr\n"},
        {"self3.nhdr", "data file: link.nhdr\n"},
        {"self4.nhdr", "data file: LIST\nself4.nhdr\nd1.raw\n"},
    };
    for (const auto& [name, data_file] : cases) {
        SCOPED_TRACE(name);
        const std::string path = dir.file(name);
        test::write_file(path, std::string("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4 2\nencoding: raw\n") + data_file);
        test::expect_load_error(path, {"is this header itself"});
    }
}

TEST(NrrdBadInput, CorruptGzipStream) {
    test::TempDir dir;
    const Grid grid;
    const std::string path = dir.file("corrupt.nhdr");
    save_with_teem(path, grid, ScalarType::u8, 0, {nrrdEncodingGzip, airEndianLittle});
    const std::string data = dir.file("corrupt.raw.gz");
    ASSERT_TRUE(std::filesystem::exists(data));
    auto bytes = test::read_file(data);
    for (std::size_t n = 10; n < bytes.size(); ++n) bytes[n] ^= 0x5A;  // keep the gzip magic
    test::write_file(data, bytes);
    test::expect_load_error(path, {"cannot read NRRD data"});
}

TEST(NrrdBadInput, StandardInputAsDataFileIsRefused) {
    test::TempDir dir;
    const std::string path = dir.file("stdin.nhdr");
    test::write_file(path, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                           "data file: /dev/zero\n");
    test::expect_load_error(path, {"/dev/zero", "not a regular file"});
}

// Float frames of the grid plus 100 t, in the axis order `sizes` gives (the frame axis first
// or last), after the header `fields`.
std::string series_data(const Grid& grid, int frames, bool frame_axis_first) {
    const std::vector<double> values = grid.values();
    std::vector<double> out(values.size() * std::size_t(frames));
    for (int t = 0; t < frames; ++t)
        for (std::size_t n = 0; n < values.size(); ++n)
            out[frame_axis_first ? n * std::size_t(frames) + std::size_t(t) : std::size_t(t) * values.size() + n] =
                values[n] + 100.0 * t;
    const auto bytes = test::encode_samples(out, ScalarType::f32, false);
    return {bytes.begin(), bytes.end()};
}

TEST(NrrdFrames, TimeSeriesAndComponentsReadOneVolume) {
    const Grid grid;
    const std::string size3 = std::to_string(grid.nx) + " " + std::to_string(grid.ny) + " " + std::to_string(grid.nz);
    struct Case {
        std::string fields;
        bool first;
        std::string note;
    } cases[] = {
        {"sizes: " + size3 + " 3\nkinds: domain domain domain time\n", false, "3 time frames"},
        {"sizes: 3 " + size3 + "\nkinds: vector domain domain domain\n", true, "3 components"},
        {"space: left-posterior-superior\nsizes: " + size3 + " 3\nspace directions: (1,0,0) (0,2,0) (0,0,3) none\n",
         false, "3 time frames"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.fields);
        test::TempDir dir;
        const std::string path = dir.file("series.nrrd");
        test::write_file(path, attached_nrrd("type: float\ndimension: 4\n" + c.fields + "endian: little\nencoding: raw\n",
                                             series_data(grid, 3, c.first)));
        LoadOptions options;
        options.frame = 2;
        const VolumePtr volume = load_volume(path, options);
        test::expect_grid(*volume, grid, 200.0);
        ASSERT_EQ(volume->notes().size(), 1u);
        EXPECT_NE(volume->notes()[0].find(c.note), std::string::npos) << volume->notes()[0];
        options.frame = 3;
        test::expect_load_error(path, {"volume.frame 3 is out of range"}, options);
    }
}

TEST(NrrdBadInput, FiveDimensionsAreRefused) {
    test::TempDir dir;
    const std::string path = dir.file("5d.nrrd");
    test::write_file(path, attached_nrrd("type: uint8\ndimension: 5\nsizes: 2 2 2 2 2\nencoding: raw\n",
                                         std::string(32, 'x')));
    test::expect_load_error(path, {"5 axes"});
}

}  // namespace
}  // namespace vs
