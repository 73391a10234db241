// load_volume() itself: format choice, missing paths, progress reporting and cancellation.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::Grid;

TEST(LoadVolume, MissingPath) {
    test::expect_load_error("/nonexistent/folder/volume.nrrd", {"no such file or folder"});
}

// A link loop, for the volume itself or a data file its header names, is not a missing file.
TEST(LoadVolume, ALinkLoopIsNotAMissingFile) {
    test::TempDir dir;
    std::filesystem::create_symlink("b.nrrd", dir.file("a.nrrd"));
    std::filesystem::create_symlink("a.nrrd", dir.file("b.nrrd"));
    test::expect_load_error(dir.file("a.nrrd"), {"Too many levels of symbolic links"});
    test::write_file(dir.file("v.nhdr"), "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                                         "data file: a.nrrd\n");
    test::expect_load_error(dir.file("v.nhdr"), {"a.nrrd", "Too many levels of symbolic links"});
}

TEST(LoadVolume, UnrecognisedFormat) {
    test::TempDir dir;
    const std::string path = dir.file("notes.xyz");
    test::write_file(path, "just text");
    test::expect_load_error(path, {"unrecognised volume format"});
}

TEST(LoadVolume, SniffsNrrdWithoutExtension) {
    test::TempDir dir;
    const std::string path = dir.file("volume_without_extension");
    std::string text = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 1\nencoding: raw\n\n";
    text += std::string("\x01\x02\x03\x04", 4);
    test::write_file(path, text);
    const VolumePtr volume = load_volume(path);
    EXPECT_EQ(volume->dims(), glm::ivec3(2, 2, 1));
    EXPECT_EQ(volume->at(1, 1, 0), 4.0f);
    EXPECT_EQ(volume->name(), "volume_without_extension");
}

TEST(LoadVolume, ProgressRisesToOne) {
    test::TempDir dir;
    Grid grid;
    grid.nx = grid.ny = grid.nz = 128;  // > 1 MiB voxels, so conversion reports in chunks
    const std::string path = dir.file("cube_128x128x128_uint16.raw");
    test::write_file(path, test::encode_samples(grid.values(), ScalarType::u16, false));
    // Read (not mapped), the file is copied in chunks, each reporting.
    std::vector<double> reports;
    LoadOptions options;
    options.map_files = false;
    options.progress = [&](double f) { reports.push_back(f); };
    load_volume(path, options);
    ASSERT_GE(reports.size(), 4u);
    EXPECT_EQ(reports.front(), 0.0);
    EXPECT_EQ(reports.back(), 1.0);
    for (std::size_t n = 1; n < reports.size(); ++n) EXPECT_GE(reports[n], reports[n - 1]);
    // Mapped, there is nothing to copy, but progress still ends at one.
    reports.clear();
    options.map_files = true;
    ASSERT_TRUE(load_volume(path, options)->voxels().is_borrowed());
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.back(), 1.0);
    for (std::size_t n = 1; n < reports.size(); ++n) EXPECT_GE(reports[n], reports[n - 1]);
}

TEST(LoadVolume, CancelledBeforeStart) {
    test::TempDir dir;
    const std::string path = dir.file("v_4x4x4_uint8.raw");
    test::write_file(path, std::vector<unsigned char>(64, 1));
    std::atomic<bool> cancel{true};
    LoadOptions options;
    options.cancel = &cancel;
    test::expect_load_error(path, {"cancelled"}, options);
}

TEST(LoadVolume, CancelledMidwayFromTheProgressCallback) {
    test::TempDir dir;
    Grid grid;
    grid.nx = grid.ny = grid.nz = 128;
    const std::string path = dir.file("cube_128x128x128_float32.raw");
    test::write_file(path, test::encode_samples(grid.values(), ScalarType::f32, false));
    std::atomic<bool> cancel{false};
    double last = 0.0;
    LoadOptions options;
    options.cancel = &cancel;
    options.progress = [&](double f) {
        last = f;
        if (f > 0.3) cancel = true;  // as a UI's cancel button would, from another thread
    };
    test::expect_load_error(path, {"cancelled"}, options);
    EXPECT_LT(last, 1.0);
}

}  // namespace
}  // namespace vs
