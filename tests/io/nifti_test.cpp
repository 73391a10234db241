// NIfTI: round trips through nifticlib's own writer (NIfTI-1 .nii/.nii.gz/.hdr+.img, NIfTI-2,
// every type), scl_slope/scl_inter and pixdim, a real ITK example file, and bad input.
#include <gtest/gtest.h>
#include <nifti2_io.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <cstring>
#include <filesystem>

#include "core/io/load_volume.h"
#include "format_writer_helpers.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::Grid;
using test::offset_for;
using test::write_with_nifticlib;
using test::NiftiWrite;
using test::nifti_datatype;
using test::write_series_with_nifticlib;

TEST(NiftiRoundTrip, EveryTypeAndFileKind) {
    test::TempDir dir;
    const Grid grid;
    const std::pair<const char*, int> kinds[] = {{".nii", NIFTI_FTYPE_NIFTI1_1},
                                                 {".nii.gz", NIFTI_FTYPE_NIFTI1_1},
                                                 {".hdr", NIFTI_FTYPE_NIFTI1_2},
                                                 {"_v2.hdr", NIFTI_FTYPE_NIFTI2_2},
                                                 {"_v2.nii", NIFTI_FTYPE_NIFTI2_1},
                                                 {"_v2.nii.gz", NIFTI_FTYPE_NIFTI2_1}};
    for (ScalarType type : test::all_scalar_types()) {
        for (const auto& [suffix, file_type] : kinds) {
            const std::string path = dir.file(std::string(scalar_type_name(type)) + suffix);
            SCOPED_TRACE(path);
            NiftiWrite how;
            how.file_type = file_type;
            write_with_nifticlib(path, grid, type, offset_for(type), how);
            const VolumePtr volume = load_volume(path);
            EXPECT_EQ(volume->source_type(), type);
            EXPECT_NEAR(volume->spacing().x, 0.8, 1e-6);
            EXPECT_NEAR(volume->spacing().y, 0.9, 1e-6);
            EXPECT_NEAR(volume->spacing().z, 2.5, 1e-6);
            test::expect_grid(*volume, grid, offset_for(type));
        }
    }
}

TEST(NiftiRoundTrip, VersionTwoHeaderIsReallyWritten) {
    test::TempDir dir;
    const std::string path = dir.file("v2.nii");
    NiftiWrite how;
    how.file_type = NIFTI_FTYPE_NIFTI2_1;
    write_with_nifticlib(path, Grid{}, ScalarType::u8, 0, how);
    const auto bytes = test::read_file(path);
    ASSERT_GE(bytes.size(), 544u);
    EXPECT_EQ(std::memcmp(bytes.data() + 4, "n+2", 3), 0);  // NIfTI-2 magic
}

TEST(NiftiRoundTrip, AppliesSlopeAndIntercept) {
    test::TempDir dir;
    const Grid grid;
    const std::string path = dir.file("scaled.nii");
    NiftiWrite how;
    how.slope = 2.0;
    how.intercept = -1024.0;
    write_with_nifticlib(path, grid, ScalarType::i16, 0, how);
    const VolumePtr volume = load_volume(path);
    EXPECT_EQ(volume->source_type(), ScalarType::i16);
    for (int k = 0; k < grid.nz; ++k)
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i)
                ASSERT_FLOAT_EQ(volume->at(i, j, k), float(2.0 * grid.value(i, j, k) - 1024.0));
}

TEST(NiftiRoundTrip, UnsetPixdimMeansUnitSpacing) {
    test::TempDir dir;
    const std::string path = dir.file("nopixdim.nii");
    NiftiWrite how;
    how.pixdim = {0.0, -2.0, 1.0};  // 0: unset; negative: a flipped axis, same step
    write_with_nifticlib(path, Grid{}, ScalarType::u8, 0, how);
    EXPECT_EQ(load_volume(path)->spacing(), glm::dvec3(1.0, 2.0, 1.0));
}

// The real MR head from Debian's insighttoolkit5-examples (tests/io/fetch_real_data.sh).
TEST(NiftiRealData, ItkKmeansExample) {
    const char* env = std::getenv("VSEEDS_REAL_NIFTI");
    const std::string path = env ? env : std::string(VSEEDS_REAL_DATA_DIR) + "/KmeansTest_T1UCharRaw.nii.gz";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << path << " is absent: run tests/io/fetch_real_data.sh " << VSEEDS_REAL_DATA_DIR
                     << " (or set VSEEDS_REAL_NIFTI)";
    const VolumePtr volume = load_volume(path);
    EXPECT_GT(volume->nx(), 16);
    EXPECT_GT(volume->ny(), 16);
    EXPECT_GT(volume->nz(), 16);
    EXPECT_GT(volume->range().max, volume->range().min);
    // Cross-check against nifticlib's own reading of the same file.
    nifti_image* nim = nifti_image_read(path.c_str(), 1);
    ASSERT_NE(nim, nullptr);
    ASSERT_EQ(std::size_t(nim->nvox), volume->voxel_count());
    // Despite its name the file holds int16; compare whichever integer type it declares.
    EXPECT_EQ(nifti_datatype(volume->source_type()), nim->datatype);
    const double slope = nim->scl_slope != 0.0 ? nim->scl_slope : 1.0;
    const double inter = nim->scl_slope != 0.0 ? nim->scl_inter : 0.0;
    auto raw_value = [&](std::size_t n) -> double {
        switch (nim->datatype) {
            case DT_UINT8: return static_cast<const std::uint8_t*>(nim->data)[n];
            case DT_INT16: return static_cast<const std::int16_t*>(nim->data)[n];
            case DT_UINT16: return static_cast<const std::uint16_t*>(nim->data)[n];
            default: ADD_FAILURE() << "unexpected datatype " << nim->datatype; return 0;
        }
    };
    for (std::size_t n = 0; n < volume->voxel_count(); n += 101)
        ASSERT_FLOAT_EQ(volume->voxels().at(n), float(slope * raw_value(n) + inter)) << "voxel " << n;
    nifti_image_free(nim);
}

TEST(NiftiBadInput, TruncatedData) {
    test::TempDir dir;
    const std::string path = dir.file("cut.nii");
    write_with_nifticlib(path, Grid{}, ScalarType::f32, 0, {});
    auto bytes = test::read_file(path);
    bytes.resize(bytes.size() - 40);
    test::write_file(path, bytes);
    test::expect_load_error(path, {"truncated"});
}

TEST(NiftiBadInput, TruncatedGzip) {
    test::TempDir dir;
    Grid big;
    big.nx = big.ny = big.nz = 40;
    const std::string path = dir.file("cut.nii.gz");
    write_with_nifticlib(path, big, ScalarType::f32, 0, {});
    auto bytes = test::read_file(path);
    bytes.resize(bytes.size() / 2);
    test::write_file(path, bytes);
    test::expect_load_error(path, {"truncated"});
}

// Every voxel decompresses, but the gzip trailer (CRC and size) is gone, or its checksum is
// wrong: the file was cut short or damaged, and nifticlib would not say.
TEST(NiftiBadInput, GzipWithoutItsTrailerOrWithAWrongChecksum) {
    test::TempDir dir;
    for (const ScalarType type : {ScalarType::u8, ScalarType::f32}) {
        const std::string path = dir.file("short.nii.gz");
        write_with_nifticlib(path, Grid{}, type, 0, {});
        auto bytes = test::read_file(path);
        auto cut = bytes;
        cut.resize(cut.size() - 8);
        test::write_file(path, cut);
        test::expect_load_error(path, {"truncated compressed data", "trailer"});
        bytes[bytes.size() - 8] ^= 0xff;  // the CRC's first byte
        test::write_file(path, bytes);
        test::expect_load_error(path, {"corrupt compressed data", "incorrect data check"});
    }
}

// Rewrites the int16 dim[] of a NIfTI-1 header in place (offset 40, native order as written).
void patch_nifti1_dims(const std::string& path, std::int16_t nx, std::int16_t ny, std::int16_t nz,
                       std::int16_t ndim = 3, std::int16_t nt = 1) {
    auto bytes = test::read_file(path);
    const std::int16_t dims[5] = {ndim, nx, ny, nz, nt};
    std::memcpy(bytes.data() + 40, dims, sizeof dims);
    test::write_file(path, bytes);
}

TEST(NiftiBadInput, HeaderClaimsMoreThanTheFileHolds) {
    test::TempDir dir;
    const std::string path = dir.file("liar.nii");
    write_with_nifticlib(path, Grid{}, ScalarType::u8, 0, {});
    patch_nifti1_dims(path, 32000, 32000, 32000);  // 3.3e13 voxels: above the volume limit
    test::expect_load_error(path, {"exceed the limit"});
    patch_nifti1_dims(path, 1000, 1000, 100);  // 1e8 bytes promised, 408 held
    test::expect_load_error(path, {"truncated", "100000000 bytes"});
}

TEST(NiftiFrames, OneFrameOfATimeSeriesOrOneComponentIsRead) {
    for (const int axis : {4, 5}) {
        SCOPED_TRACE(axis);
        test::TempDir dir;
        const Grid grid;
        const std::string path = dir.file("series.nii.gz");
        write_series_with_nifticlib(path, grid, 3, axis);
        for (const int frame : {0, 2}) {
            LoadOptions options;
            options.frame = frame;
            const VolumePtr volume = load_volume(path, options);
            test::expect_grid(*volume, grid, 100.0 * frame);
            ASSERT_EQ(volume->notes().size(), 1u);
            EXPECT_NE(volume->notes()[0].find(axis == 4 ? "3 time frames" : "3 components"), std::string::npos)
                << volume->notes()[0];
        }
        LoadOptions beyond;
        beyond.frame = 3;
        test::expect_load_error(path, {"volume.frame 3 is out of range", "frames 0..2"}, beyond);
    }
}

TEST(NiftiFrames, AThreeDimensionalFileHasOnlyFrameZero) {
    test::TempDir dir;
    const std::string path = dir.file("plain.nii");
    write_with_nifticlib(path, Grid{}, ScalarType::u8, 0, {});
    EXPECT_TRUE(load_volume(path)->notes().empty());
    LoadOptions options;
    options.frame = 1;
    test::expect_load_error(path, {"volume.frame 1 is out of range", "1 volume"}, options);
}

TEST(NiftiBadInput, TwoAxesBeyondTheThirdAreRefused) {
    test::TempDir dir;
    const std::string path = dir.file("5d.nii");
    const std::int64_t dims[8] = {5, 4, 4, 4, 2, 3, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, DT_UINT8, 1);
    nifti_set_filenames(nim, path.c_str(), 0, 1);
    nifti_image_write(nim);
    nifti_image_free(nim);
    test::expect_load_error(path, {"more than one axis beyond the third"});
}

TEST(NiftiBadInput, TruncatedSeriesIsRefused) {
    test::TempDir dir;
    const std::string path = dir.file("4d.nii");
    write_with_nifticlib(path, Grid{}, ScalarType::u8, 0, {});
    patch_nifti1_dims(path, 5, 4, 3, 4, 3);  // promises 3 frames, holds one
    test::expect_load_error(path, {"truncated"});
}

TEST(NiftiBadInput, UnsupportedDatatype) {
    test::TempDir dir;
    const std::string path = dir.file("rgb.nii");
    const int64_t dims[8] = {3, 4, 4, 4, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, DT_RGB24, 1);
    nifti_set_filenames(nim, path.c_str(), 0, 1);
    nifti_image_write(nim);
    nifti_image_free(nim);
    test::expect_load_error(path, {"unsupported NIfTI datatype", "RGB"});
}

TEST(NiftiBadInput, MissingImageFile) {
    test::TempDir dir;
    const std::string path = dir.file("pair.hdr");
    NiftiWrite how;
    how.file_type = NIFTI_FTYPE_NIFTI1_2;
    write_with_nifticlib(path, Grid{}, ScalarType::u8, 0, how);
    std::filesystem::remove(dir.file("pair.img"));
    test::expect_load_error(path, {"pair.img"});
}

TEST(NiftiBadInput, GarbageHeader) {
    test::TempDir dir;
    const std::string path = dir.file("garbage.nii");
    test::write_file(path, std::string(400, 'z'));
    test::expect_load_error(path, {"not a readable NIfTI"});
}


// A slope that scales finite data past float's range is refused, not turned into a zero volume.
TEST(NiftiBadInput, SlopeBeyondFloatRange) {
    test::TempDir dir;
    const Grid grid;
    NiftiWrite how;
    how.slope = 3e38;
    const std::string path = dir.file("huge_slope.nii");
    write_with_nifticlib(path, grid, ScalarType::u8, 0, how);
    test::expect_load_error(path, {"huge_slope.nii", "scl_slope", "beyond the float range"});
}

// NaN and Inf voxels are counted (and set to the minimum) as in every other format.
TEST(NiftiRoundTrip, NonFiniteVoxelsAreCounted) {
    test::TempDir dir;
    const Grid grid;
    NiftiWrite how;
    how.values = grid.values();
    how.values[3] = std::nan("");
    how.values[7] = std::numeric_limits<double>::infinity();
    how.values[11] = -std::numeric_limits<double>::infinity();
    const std::string path = dir.file("nan.nii");
    write_with_nifticlib(path, grid, ScalarType::f32, 0, how);
    const VolumePtr volume = load_volume(path);
    EXPECT_EQ(volume->non_finite_count(), 3u);
    EXPECT_EQ(volume->voxels().at(3), volume->range().min);
}

// A slope of NaN or Inf cannot scale anything: the data is read unscaled and a note says so.
// (A slope of 0 means "no scaling"; nifticlib's writer then stores no intercept either.)
TEST(NiftiRoundTrip, UnusableSlopeIsIgnoredWithANote) {
    for (const double slope : {std::nan(""), std::numeric_limits<double>::infinity()}) {
        SCOPED_TRACE(slope);
        test::TempDir dir;
        const Grid grid;
        NiftiWrite how;
        how.slope = slope;
        how.intercept = 5.0;
        const std::string path = dir.file("slope.nii");
        write_with_nifticlib(path, grid, ScalarType::u8, 0, how);
        const VolumePtr volume = load_volume(path);
        test::expect_grid(*volume, grid);
        ASSERT_EQ(volume->notes().size(), 1u);
        EXPECT_NE(volume->notes()[0].find("scl_slope"), std::string::npos) << volume->notes()[0];
        EXPECT_NE(volume->notes()[0].find("unscaled"), std::string::npos) << volume->notes()[0];
    }
}

// Uncompressed, unscaled .nii and .hdr/.img of a storage type are mapped from vox_offset;
// .nii.gz, scaled files and converted types are read; both paths give the same voxels.
TEST(NiftiMapped, UncompressedFilesAreMappedEveryTypeAgreesWithTheReadPath) {
    test::TempDir dir;
    const Grid grid;
    for (const ScalarType type : test::all_scalar_types()) {
        const bool storage_type = type != ScalarType::u32 && type != ScalarType::i32 && type != ScalarType::f64;
        for (const char* ext : {".nii", ".hdr", ".nii.gz"}) {
            const std::string path = dir.file(std::string("m_") + scalar_type_name(type) + ext);
            NiftiWrite how;
            if (std::string(ext) == ".hdr") how.file_type = NIFTI_FTYPE_NIFTI1_2;  // .hdr + .img
            write_with_nifticlib(path, grid, type, offset_for(type), how);
            SCOPED_TRACE(path);
            LoadOptions read_only;
            read_only.map_files = false;
            const auto mapped = load_volume(path);
            const auto read = load_volume(path, read_only);
            test::expect_grid(*mapped, grid, offset_for(type));
            EXPECT_EQ(mapped->voxels().is_borrowed(), storage_type && std::string(ext) != ".nii.gz");
            EXPECT_FALSE(read->voxels().is_borrowed());
            EXPECT_EQ(mapped->voxels().type(), storage_type_for(type));
            EXPECT_EQ(read->voxels().type(), storage_type_for(type));
            EXPECT_EQ(mapped->voxels().to_floats(), read->voxels().to_floats());
        }
    }
    // Scaled data becomes float32 and is read, never mapped.
    NiftiWrite scaled;
    scaled.slope = 2.0;
    scaled.intercept = -1.0;
    write_with_nifticlib(dir.file("scaled.nii"), grid, ScalarType::u8, 0.0, scaled);
    const auto volume = load_volume(dir.file("scaled.nii"));
    EXPECT_FALSE(volume->voxels().is_borrowed());
    EXPECT_EQ(volume->voxels().type(), StorageType::f32);
    EXPECT_EQ(volume->at(1, 0, 0), float(2.0 * grid.value(1, 0, 0) - 1.0));
}

}  // namespace
}  // namespace vs
