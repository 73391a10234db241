// NIfTI vox_offset values that would read the header as voxels are refused.
#include <gtest/gtest.h>
#include <nifti2_io.h>

#include <cstring>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

// A 5x4x3 uint8 .nii written by nifticlib, then its float vox_offset (byte 108) set to `offset`.
void write_with_offset(const std::string& path, float offset) {
    const test::Grid grid;
    const int64_t dims[8] = {3, grid.nx, grid.ny, grid.nz, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, DT_UINT8, 1);
    ASSERT_NE(nim, nullptr);
    ASSERT_EQ(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
    nifti_image_write(nim);
    nifti_image_free(nim);
    auto bytes = test::read_file(path);
    ASSERT_GT(bytes.size(), 112u);
    std::memcpy(bytes.data() + 108, &offset, sizeof offset);
    test::write_file(path, bytes);
}

TEST(NiftiBadInput, VoxOffsetInsideTheHeaderIsRefused) {
    test::TempDir dir;
    for (const float offset : {10.0f, -1000.0f, 348.0f}) {
        const std::string path = dir.file("low_offset.nii");
        write_with_offset(path, offset);
        test::expect_load_error(path, {"low_offset.nii", "vox_offset", "352"});
    }
}

TEST(NiftiBadInput, TheUsualVoxOffsetStillLoads) {
    test::TempDir dir;
    const std::string path = dir.file("usual.nii");
    write_with_offset(path, 352.0f);
    EXPECT_EQ(load_volume(path)->dims(), glm::ivec3(5, 4, 3));
}

}  // namespace
}  // namespace vs
