// Box reads (LoadOptions::box_of) of every file format and encoding: each box equals the whole
// read's box copied out, and the formats that read only the box never need the rest of the file.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "box_read_helpers.h"
#include "dicom_slice_writer.h"
#include "core/io/load_volume.h"
#include "core/scene_file/scene_volume.h"
#include "core/volume/volume_box.h"
#include "format_writer_helpers.h"
#include "io_test_helpers.h"
#include "oriented_fixture_helpers.h"

namespace vs {
namespace {

using test::Grid;

// Big enough for splits into 4 parts with ghost 3 to leave boxes that touch no face, small enough
// to write in every type and layout; the sides differ so that a swapped axis shows.
Grid box_grid() {
    Grid grid;
    grid.nx = 13;
    grid.ny = 11;
    grid.nz = 9;
    return grid;
}

// A folder for the fixtures, the grid they hold, and how many boxes the test compared, reported
// in its output (a test that compares none fails).
class BoxRead : public ::testing::Test {
protected:
    void TearDown() override {
        EXPECT_GT(compared, 0);
        std::printf("[ measured ] %d box reads compared with the whole read's box\n", compared);
    }
    test::TempDir dir;
    const Grid grid = box_grid();
    int compared = 0;
};

TEST_F(BoxRead, RawEveryTypeByteOrderAndHeader) {
    for (ScalarType type : test::all_scalar_types())
        for (bool big_endian : {false, true})
            for (std::size_t header : {std::size_t(0), std::size_t(3)}) {
                const std::string path = dir.file(std::string(scalar_type_name(type)) + (big_endian ? "_be" : "_le") +
                                                  std::to_string(header) + ".bin");
                std::vector<unsigned char> bytes(header, 0xEE);
                const auto samples = test::encode_samples(grid.values(test::offset_for(type)), type, big_endian);
                bytes.insert(bytes.end(), samples.begin(), samples.end());
                test::write_file(path, bytes);
                LoadOptions options;
                options.raw = RawLayout{grid.nx, grid.ny, grid.nz, type, big_endian, {0.5, 1.5, 2.5}, header};
                compared += test::expect_box_reads_match(path, options);
            }
}

TEST_F(BoxRead, RawByName) {
    const std::string path = dir.file("volume_13x11x9_uint16.raw");
    test::write_file(path, test::encode_samples(grid.values(), ScalarType::u16, false));
    compared += test::expect_box_reads_match(path);
}

TEST_F(BoxRead, NrrdEveryTypeEncodingEndianAndFile) {
    for (ScalarType type : test::all_scalar_types())
        for (const NrrdEncoding* encoding : {nrrdEncodingRaw, nrrdEncodingGzip, nrrdEncodingAscii, nrrdEncodingHex})
            for (int endian : {airEndianLittle, airEndianBig})
                for (const char* ext : {".nrrd", ".nhdr"}) {
                    const std::string path = dir.file(std::string(scalar_type_name(type)) + "_" + encoding->name +
                                                      "_" + std::to_string(endian) + ext);
                    test::save_with_teem(path, grid, type, test::offset_for(type), {encoding, endian, endian == airEndianBig});
                    compared += test::expect_box_reads_match(path);
                }
}

// A 4-D float NRRD of three frames (frame t: the grid plus 100 t), the frames the slowest axis or
// the fastest (components per voxel, read whole: core/io/README.md, "Loading a box").
std::string write_nrrd_series(const test::TempDir& dir, const Grid& grid, bool gzip, bool frames_first,
                              const std::string& byte_skip) {
    const std::vector<double> values = grid.values();
    std::vector<double> all(values.size() * 3);
    for (int t = 0; t < 3; ++t)
        for (std::size_t n = 0; n < values.size(); ++n)
            all[frames_first ? n * 3 + std::size_t(t) : std::size_t(t) * values.size() + n] = values[n] + 100.0 * t;
    std::vector<unsigned char> data(byte_skip == "5" ? 5 : 0, 0xEE);
    const auto samples = test::encode_samples(all, ScalarType::f32, false);
    data.insert(data.end(), samples.begin(), samples.end());
    const std::string size3 = std::to_string(grid.nx) + " " + std::to_string(grid.ny) + " " + std::to_string(grid.nz);
    const std::string path = dir.file(std::string("series_") + (gzip ? "gz" : "raw") + (frames_first ? "_first" : "_last") +
                                      "_skip" + byte_skip + ".nrrd");
    std::string header = "NRRD0004\ntype: float\ndimension: 4\n";
    header += frames_first ? "sizes: 3 " + size3 + "\nkinds: vector domain domain domain\n"
                           : "space: right-anterior-superior\nsizes: " + size3 +
                                 " 3\nspace directions: (0.5,0,0) (0,1.5,0) (0,0,2.5) none\n"
                                 "space origin: (10,-20,30)\nkinds: domain domain domain time\n";
    header += std::string("endian: little\nencoding: ") + (gzip ? "gzip" : "raw") + "\nbyte skip: " + byte_skip + "\n\n";
    std::vector<unsigned char> file(header.begin(), header.end());
    const auto payload = gzip ? test::compress(data, true) : data;
    file.insert(file.end(), payload.begin(), payload.end());
    test::write_file(path, file);
    return path;
}

TEST_F(BoxRead, NrrdFramesAndByteSkip) {
    for (bool gzip : {false, true})
        for (bool frames_first : {false, true})
            for (const char* skip : {"0", "5"}) {
                const std::string path = write_nrrd_series(dir, grid, gzip, frames_first, skip);
                LoadOptions options;
                options.frame = 1;
                compared += test::expect_box_reads_match(path, options);
            }
}

TEST_F(BoxRead, NiftiEveryTypeAndFileKind) {
    const std::pair<const char*, int> kinds[] = {{".nii", NIFTI_FTYPE_NIFTI1_1},     {".nii.gz", NIFTI_FTYPE_NIFTI1_1},
                                                 {".hdr", NIFTI_FTYPE_NIFTI1_2},     {"_v2.hdr", NIFTI_FTYPE_NIFTI2_2},
                                                 {"_v2.nii", NIFTI_FTYPE_NIFTI2_1}, {"_v2.nii.gz", NIFTI_FTYPE_NIFTI2_1}};
    for (ScalarType type : test::all_scalar_types())
        for (const auto& [ext, file_type] : kinds)
            for (bool scaled : {false, true}) {
                const std::string path =
                    dir.file(std::string(scalar_type_name(type)) + (scaled ? "_scaled" : "") + ext);
                test::NiftiWrite how;
                how.file_type = file_type;
                if (scaled) {
                    how.slope = 2.0;
                    how.intercept = -10.0;
                }
                test::write_with_nifticlib(path, grid, type, test::offset_for(type), how);
                compared += test::expect_box_reads_match(path);
            }
}

// An ANALYZE-style pair with both files gzipped (nifticlib writes .hdr.gz and .img.gz), opened
// by its image file.
TEST_F(BoxRead, NiftiGzippedPair) {
    for (bool scaled : {false, true}) {
        const std::string stem = dir.file(scaled ? "pair_scaled" : "pair");
        test::NiftiWrite how;
        how.file_type = NIFTI_FTYPE_NIFTI1_2;
        how.slope = scaled ? 0.5 : 0.0;
        test::write_with_nifticlib(stem + ".hdr.gz", grid, ScalarType::i16, -60, how);
        ASSERT_TRUE(std::filesystem::exists(stem + ".img.gz"));
        compared += test::expect_box_reads_match(stem + ".img.gz");
    }
}

TEST_F(BoxRead, NiftiFrames) {
    for (int axis : {4, 5})
        for (const char* ext : {".nii", ".nii.gz"}) {
            const std::string path = dir.file("series" + std::to_string(axis) + ext);
            test::write_series_with_nifticlib(path, grid, 3, axis);
            LoadOptions options;
            options.frame = 2;
            compared += test::expect_box_reads_match(path, options);
        }
}

TEST_F(BoxRead, MetaImageEveryTypeOrderCompressionAndLayout) {
    test::for_each_metaimage(dir, grid, [&](const std::string& path, ScalarType) {
        compared += test::expect_box_reads_match(path);
    });
}

// Oriented files in every format that states a place, read plain and with each override: the
// box sits where copy_box puts it in the overridden space.
TEST_F(BoxRead, OrientedFilesAndOverrides) {
    const test::StoredGrid g = test::store_object(test::storages()[2], {13, 11, 9}, {0.7, 1.1, 1.9});
    std::vector<std::string> paths = {dir.file("ras.nrrd"), dir.file("lps.nhdr"), dir.file("sform.nii"),
                                      dir.file("qform.nii.gz"), dir.file("oriented.mha")};
    test::write_nrrd_oriented(paths[0], g, "RAS");
    test::write_nrrd_oriented(paths[1], g, "LPS");
    test::write_nifti_oriented(paths[2], g, false);
    test::write_nifti_oriented(paths[3], g, true);
    test::write_metaimage_oriented(paths[4], g);
    LoadOptions spacing, origin, orientation;
    spacing.spacing = glm::dvec3(0.25, 2.0, 3.5);
    origin.origin = glm::dvec3(-7.0, 3.5, 120.25);
    orientation.orientation = "RAI";
    for (const std::string& path : paths)
        for (const LoadOptions& options : {LoadOptions{}, spacing, origin, orientation})
            compared += test::expect_box_reads_match(path, options);
}

TEST(BoxReadErrors, BoxOutsideTheGridOrEmptyIsRefusedNamingFileAndBox) {
    test::TempDir dir;
    const Grid grid = box_grid();
    const std::string raw = dir.file("volume_13x11x9_uint8.raw");
    test::write_file(raw, test::encode_samples(grid.values(), ScalarType::u8, false));
    const std::string nrrd = dir.file("volume.nrrd");
    test::save_with_teem(nrrd, grid, ScalarType::i16, 0, {nrrdEncodingGzip, airEndianLittle});
    const std::string ascii = dir.file("ascii.nrrd");  // read whole, the box copied out
    test::save_with_teem(ascii, grid, ScalarType::u8, 0, {nrrdEncodingAscii, airEndianLittle});
    for (const std::string& path : {raw, nrrd, ascii}) {
        SCOPED_TRACE(path);
        test::expect_load_error(path, {path, "[0, 13) x [0, 12) x [0, 9)", "outside the grid of 11"},
                                test::box_options({}, {{0, 0, 0}, {13, 12, 9}}, {13, 11, 9}));
        test::expect_load_error(path, {path, "[-1, 4)", "outside"},
                                test::box_options({}, {{-1, 0, 0}, {4, 4, 4}}, {13, 11, 9}));
        test::expect_load_error(path, {path, "[2, 2)", "empty"},
                                test::box_options({}, {{0, 2, 0}, {4, 2, 4}}, {13, 11, 9}));
    }
}

TEST_F(BoxRead, ImageStacks) {
    for (ScalarType type : test::all_scalar_types()) {
        const std::string path = dir.file(std::string(scalar_type_name(type)) + ".tif");
        test::write_multipage_tiff(path, grid, type, test::offset_for(type));
        compared += test::expect_box_reads_match(path);
    }
    for (const char* ext : {".png", ".tif"}) {
        const std::filesystem::path folder = dir.path() / (std::string("folder") + ext);
        std::filesystem::create_directories(folder);
        for (int k = 0; k < grid.nz; ++k)
            test::write_image((folder / ("slice" + std::to_string(k + 1) + ext)).string(), grid.nx, grid.ny,
                              ScalarType::u16, test::slice_samples(grid, k, ScalarType::u16, 0));
        compared += test::expect_box_reads_match(folder.string());
    }
}

// A folder whose images outside the box's slices are garbage: the box reads as from the intact
// folder (those files are never opened), the whole is refused.
TEST(BoxReadAlone, ImageFolderSlicesOutsideTheBoxAreNeverRead) {
    test::TempDir dir;
    const Grid grid = box_grid();
    const glm::ivec3 dims{grid.nx, grid.ny, grid.nz};
    const GridBox box{{2, 1, 3}, {11, 9, 6}};
    auto slice = [&](int k) { return dir.file("slice" + std::to_string(k + 1) + ".png"); };
    for (int k = 0; k < grid.nz; ++k)
        test::write_image(slice(k), grid.nx, grid.ny, ScalarType::u8, test::slice_samples(grid, k, ScalarType::u8, 0));
    const VolumePtr whole = load_volume(dir.path().string());
    for (int k = 0; k < grid.nz; ++k)
        if (k != 0 && (k < box.lo.z || k >= box.hi.z)) test::write_file(slice(k), std::string("not a PNG"));
    test::expect_same_volume(*load_volume(dir.path().string(), test::box_options({}, box, dims)), *copy_box(*whole, box));
    EXPECT_THROW(load_volume(dir.path().string()), VolumeLoadError);
}

TEST_F(BoxRead, DicomSeries) {
    LoadOptions origin;
    origin.origin = glm::dvec3(-7.0, 3.5, 120.25);
    for (std::size_t n = 0; n < 3; ++n) {  // the right-handed storages: DICOM grids are right-handed
        const std::filesystem::path folder = dir.path() / test::storages()[n].name;
        std::filesystem::create_directories(folder);
        test::write_dicom_oriented(folder.string(), test::store_object(test::storages()[n], {13, 11, 9}, {0.7, 1.1, 1.9}));
        for (const LoadOptions& options : {LoadOptions{}, origin})
            compared += test::expect_box_reads_match(folder.string(), options);
    }
    // MONOCHROME1 with a rescale: the box is mirrored within the whole series' range.
    const std::filesystem::path folder = dir.path() / "monochrome1";
    std::filesystem::create_directories(folder);
    test::SliceSpec spec;
    spec.columns = grid.nx;
    spec.rows = grid.ny;
    spec.monochrome1 = true;
    spec.slope = 2.0;
    spec.intercept = -1024.0;
    spec.series_uid = test::new_series_uid();
    for (int k = 0; k < grid.nz; ++k) {
        spec.position = {0.0, 0.0, 2.5 * k};
        std::vector<double> values;
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i) values.push_back(grid.value(i, j, k));
        test::write_slice((folder / ("IM" + std::to_string(k) + ".dcm")).string(), spec, values);
    }
    compared += test::expect_box_reads_match(folder.string());
}

// The scene-level loader: phantoms evaluated only at the box's voxels, with the scene's overrides,
// and files through load_volume.
TEST_F(BoxRead, ScenePhantomsAndFiles) {
    for (const char* name : {"uniform", "sphere", "marschner-lobb", "head"})
        for (int overrides = 0; overrides < 4; ++overrides) {
            SCOPED_TRACE(std::string(name) + " overrides " + std::to_string(overrides));
            Scene scene;
            scene.volume.phantom = name;
            scene.volume.size = glm::ivec3(13, 11, 9);
            scene.volume.value = 300.0;
            if (overrides == 1) scene.volume.spacing = glm::dvec3(0.25, 2.0, 3.5);
            if (overrides == 2) scene.volume.origin = glm::dvec3(-7.0, 3.5, 120.25);
            if (overrides == 3) scene.volume.orientation = "RAI";
            compared += test::expect_box_reads_match([&](const LoadOptions& o) { return load_scene_volume(scene, o); });
        }
    Scene scene;
    scene.volume.path = dir.file("volume.nrrd");
    scene.volume.spacing = glm::dvec3(0.25, 2.0, 3.5);
    test::save_with_teem(scene.volume.path, box_grid(), ScalarType::i16, -60, {nrrdEncodingGzip, airEndianBig});
    compared += test::expect_box_reads_match([&](const LoadOptions& o) { return load_scene_volume(scene, o); });

    Scene head;
    head.volume.phantom = "head";
    try {
        load_scene_volume(head, test::box_options({}, {{0, 0, 0}, {256, 256, 129}}, {256, 256, 128}));
        ADD_FAILURE() << "a box outside the phantom's grid loaded";
    } catch (const VolumeLoadError& e) {
        EXPECT_NE(std::string(e.what()).find("phantom head"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("[0, 129)"), std::string::npos) << e.what();
    }
}

// ---- Reading the box alone: the rest of the file is never needed ----

constexpr int kHugeSide = 4096;  // 4096^3 uint8: 64 GiB, beyond the 2^34 voxels one Volume may hold
const glm::ivec3 kHugeDims{kHugeSide};
const GridBox kHugeBox{{100, 200, 1}, {164, 230, 3}};

std::size_t huge_index(int i, int j, int k) {
    return (std::size_t(k) * kHugeSide + std::size_t(j)) * kHugeSide + std::size_t(i);
}
unsigned char pattern(int i, int j, int k) { return (unsigned char)((i * 7 + j * 13 + k * 29) % 121); }

// The pattern's bytes from the grid's first voxel to the end of the box's last row.
std::vector<unsigned char> pattern_up_to_box_end(const GridBox& box) {
    const std::size_t end = huge_index(box.hi.x - 1, box.hi.y - 1, box.hi.z - 1) + 1;
    std::vector<unsigned char> bytes(end);
    for (std::size_t n = 0; n < end; ++n)
        bytes[n] = pattern(int(n % kHugeSide), int(n / kHugeSide % kHugeSide), int(n / (std::size_t(kHugeSide) * kHugeSide)));
    return bytes;
}

// A sparse file holding `header`, then a 64 GiB grid of zeros but for the box's rows of the pattern.
void write_sparse_grid(const std::string& path, const std::vector<unsigned char>& header, const GridBox& box) {
    test::write_file(path, header);
    std::filesystem::resize_file(path, header.size() + (std::uintmax_t(1) << 36));
    const int fd = ::open(path.c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    std::vector<unsigned char> row(std::size_t(box.size().x));
    for (int k = box.lo.z; k < box.hi.z; ++k)
        for (int j = box.lo.y; j < box.hi.y; ++j) {
            for (int i = box.lo.x; i < box.hi.x; ++i) row[std::size_t(i - box.lo.x)] = pattern(i, j, k);
            ASSERT_EQ(::pwrite(fd, row.data(), row.size(), off_t(header.size() + huge_index(box.lo.x, j, k))),
                      ssize_t(row.size()));
        }
    ::close(fd);
}

void expect_pattern_box(const Volume& volume, const GridBox& box) {
    ASSERT_EQ(volume.dims(), box.size());
    EXPECT_EQ(volume.voxel_count(), std::size_t(box.size().x) * box.size().y * box.size().z)
        << "the storage holds the box";
    EXPECT_FALSE(volume.voxels().is_borrowed()) << "the box is copied out of the file, never mapped";
    for (int k = 0; k < box.size().z; ++k)
        for (int j = 0; j < box.size().y; ++j)
            for (int i = 0; i < box.size().x; ++i)
                ASSERT_EQ(volume.at(i, j, k), float(pattern(box.lo.x + i, box.lo.y + j, box.lo.z + k)))
                    << "voxel " << i << "," << j << "," << k;
}

// Loads the huge grid's box (which must work) and the whole (which must be refused).
void expect_box_of_huge_grid(const std::string& path, const LoadOptions& options = {}) {
    SCOPED_TRACE(path);
    const VolumePtr volume = load_volume(path, test::box_options(options, kHugeBox, kHugeDims));
    expect_pattern_box(*volume, kHugeBox);
    EXPECT_THROW(load_volume(path, options), VolumeLoadError) << "the whole 64 GiB grid cannot be held";
}

std::vector<unsigned char> text_bytes(const std::string& text) { return {text.begin(), text.end()}; }

// A NIfTI-1 header (352 bytes, extension flag included) for the huge uint8 grid, from nifticlib's writer.
std::vector<unsigned char> huge_nifti_header(const test::TempDir& dir) {
    const std::string small = dir.file("small.nii");
    test::write_with_nifticlib(small, Grid{}, ScalarType::u8, 0, {});
    std::vector<unsigned char> header = test::read_file(small);
    header.resize(352);
    for (int a = 1; a <= 3; ++a) {  // short dim[8] at byte 40
        const std::int16_t side = kHugeSide;
        std::memcpy(header.data() + 40 + 2 * a, &side, 2);
    }
    return header;
}

std::string huge_metaimage_header(const std::string& data_file, bool compressed) {
    Grid huge;
    huge.nx = huge.ny = huge.nz = kHugeSide;
    return test::header_text(huge, ScalarType::u8, false, compressed, data_file);
}

const std::string kHugeNrrdFields = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4096 4096 4096\nendian: little\n";

TEST(BoxReadAlone, UncompressedFilesOfAGridTooBigToHold) {
    test::TempDir dir;
    const std::string raw = dir.file("huge.raw");
    write_sparse_grid(raw, {}, kHugeBox);
    LoadOptions layout;
    layout.raw = RawLayout{kHugeSide, kHugeSide, kHugeSide, ScalarType::u8, false, {1, 1, 1}, 0};
    expect_box_of_huge_grid(raw, layout);

    const std::string by_name = dir.file("huge_4096x4096x4096_uint8.raw");
    std::filesystem::create_hard_link(raw, by_name);
    expect_box_of_huge_grid(by_name);

    const std::string nrrd = dir.file("huge.nrrd");
    write_sparse_grid(nrrd, text_bytes(kHugeNrrdFields + "encoding: raw\n\n"), kHugeBox);
    expect_box_of_huge_grid(nrrd);
    const std::string nhdr = dir.file("huge.nhdr");
    test::write_file(nhdr, kHugeNrrdFields + "encoding: raw\ndata file: huge.raw\n");
    expect_box_of_huge_grid(nhdr);
    const std::string skips = dir.file("huge_skips.nrrd");  // a line and 3 bytes skipped before the data
    write_sparse_grid(skips, text_bytes(kHugeNrrdFields + "encoding: raw\nline skip: 1\nbyte skip: 3\n\nskipped\nxyz"),
                      kHugeBox);
    expect_box_of_huge_grid(skips);

    const std::string nii = dir.file("huge.nii");
    write_sparse_grid(nii, huge_nifti_header(dir), kHugeBox);
    expect_box_of_huge_grid(nii);

    const std::string mhd = dir.file("huge.mhd");
    test::write_file(mhd, huge_metaimage_header("huge.raw", false));
    expect_box_of_huge_grid(mhd);
    const std::string mha = dir.file("huge.mha");
    write_sparse_grid(mha, text_bytes(huge_metaimage_header("LOCAL", false)), kHugeBox);
    expect_box_of_huge_grid(mha);
}

// Compressed streams that end right after the box's last row: the box is inflated and kept,
// nothing after it is needed, and the whole grid is refused.
TEST(BoxReadAlone, CompressedStreamsThatEndAtTheBox) {
    test::TempDir dir;
    const std::vector<unsigned char> data = pattern_up_to_box_end(kHugeBox);

    const std::string nrrd = dir.file("huge_gzip.nrrd");
    std::vector<unsigned char> file = text_bytes(kHugeNrrdFields + "encoding: gzip\n\n");
    const auto gz = test::compress(data, true);
    file.insert(file.end(), gz.begin(), gz.end());
    test::write_file(nrrd, file);
    expect_box_of_huge_grid(nrrd);
    const std::string nhdr = dir.file("huge_gzip.nhdr");
    test::write_file(dir.file("huge.raw.gz"), gz);
    test::write_file(nhdr, kHugeNrrdFields + "encoding: gzip\ndata file: huge.raw.gz\n");
    expect_box_of_huge_grid(nhdr);
    const std::string skip = dir.file("huge_skip.nhdr");  // the byte skip applies to the inflated data
    std::vector<unsigned char> skipped = {1, 2, 3, 4};
    skipped.insert(skipped.end(), data.begin(), data.end());
    test::write_file(dir.file("huge_skip.raw.gz"), test::compress(skipped, true));
    test::write_file(skip, kHugeNrrdFields + "encoding: gzip\nbyte skip: 4\ndata file: huge_skip.raw.gz\n");
    expect_box_of_huge_grid(skip);

    const std::string nii = dir.file("huge.nii.gz");
    std::vector<unsigned char> nifti = huge_nifti_header(dir);
    nifti.insert(nifti.end(), data.begin(), data.end());
    test::write_file(nii, test::compress(nifti, true));
    expect_box_of_huge_grid(nii);

    const std::string mhd = dir.file("huge_z.mhd");
    test::write_file(dir.file("huge.zraw"), test::compress(data, false));
    test::write_file(mhd, huge_metaimage_header("huge.zraw", true));
    expect_box_of_huge_grid(mhd);
}

// A raw file cut short right after the box's last byte, and garbage everywhere but the box: the
// box reads as from the intact file, the whole is refused.
TEST(BoxReadAlone, RawFileCutAfterTheBoxOrGarbageAroundIt) {
    test::TempDir dir;
    const Grid grid = box_grid();
    const glm::ivec3 dims{grid.nx, grid.ny, grid.nz};
    // One path for every version of the file, so that the volumes' names agree too.
    const std::string path = dir.file("volume.bin");
    const auto samples = test::encode_samples(grid.values(), ScalarType::i16, true);
    test::write_file(path, samples);
    LoadOptions options;
    options.raw = RawLayout{grid.nx, grid.ny, grid.nz, ScalarType::i16, true, {1, 1, 1}, 0};
    const VolumePtr whole = load_volume(path, options);
    for (const GridBox& box : test::boxes_to_try(dims)) {
        SCOPED_TRACE(box_text(box));
        const std::size_t end = 2 * (((std::size_t(box.hi.z) - 1) * std::size_t(grid.ny) + std::size_t(box.hi.y) - 1) *
                                         std::size_t(grid.nx) + std::size_t(box.hi.x));
        const std::string& cut = path;
        test::write_file(cut, std::vector<unsigned char>(samples.begin(), samples.begin() + std::ptrdiff_t(end)));
        test::expect_same_volume(*load_volume(cut, test::box_options(options, box, dims)), *copy_box(*whole, box));
        if (end < samples.size()) test::expect_load_error(cut, {"sizes disagree"}, options);
        if (box.hi.z < dims.z)  // one slab more reaches past the cut
            test::expect_load_error(cut, {"truncated"},
                                    test::box_options(options, {box.lo, box.hi + glm::ivec3(0, 0, 1)}, dims));

        std::vector<unsigned char> garbage(samples.size(), 0xA5);
        for (int k = box.lo.z; k < box.hi.z; ++k)
            for (int j = box.lo.y; j < box.hi.y; ++j) {
                const std::size_t at = 2 * ((std::size_t(k) * std::size_t(grid.ny) + std::size_t(j)) *
                                                std::size_t(grid.nx) + std::size_t(box.lo.x));
                std::copy_n(samples.begin() + std::ptrdiff_t(at), 2 * std::size_t(box.size().x),
                            garbage.begin() + std::ptrdiff_t(at));
            }
        const std::string& messy = path;
        test::write_file(messy, garbage);
        test::expect_same_volume(*load_volume(messy, test::box_options(options, box, dims)), *copy_box(*whole, box));
    }
}

}  // namespace
}  // namespace vs
