// The format libraries print nothing of their own on stderr: the loader's one error (or a clean
// load) is all a user sees.
#include <gtest/gtest.h>

#include <string>

#include "core/util/held_stderr.h"
#include "core/util/image.h"
#include "core/util/image_io.h"
#include "io/io_test_helpers.h"

namespace vs {
namespace {

// Runs `load` with stderr captured and expects nothing on it.
template <class Load>
void expect_silent(const char* what, Load load) {
    if (!HeldStderr::holds()) GTEST_SKIP() << "a sanitizer build holds nothing back";
    ::testing::internal::CaptureStderr();
    load();
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed, "") << what << " printed on stderr";
}

// libpng's "libpng error: IDAT: CRC error", and OpenImageIO's two-line text made one line.
TEST(LibraryChatter, APngWithABadChecksumIsOneQuietError) {
    test::TempDir dir;
    for (int k = 0; k < 3; ++k) write_image(Image(8, 8, glm::vec3(0.25f * float(k))), dir.file("s_" + std::to_string(k) + ".png"));
    std::vector<unsigned char> png = test::read_file(dir.file("s_2.png"));
    const std::string bytes(png.begin(), png.end());
    const std::size_t idat = bytes.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    const std::size_t length = (std::size_t(png[idat - 4]) << 24) | (std::size_t(png[idat - 3]) << 16) |
                               (std::size_t(png[idat - 2]) << 8) | std::size_t(png[idat - 1]);
    png[idat + 4 + length] ^= 0xff;  // the chunk's CRC
    test::write_file(dir.file("s_2.png"), png);
    expect_silent("a PNG with a bad CRC", [&] {
        try {
            load_volume(dir.path().string());
            ADD_FAILURE() << "a PNG with a bad CRC loaded";
        } catch (const VolumeLoadError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("s_2.png"), std::string::npos) << message;
            EXPECT_NE(message.find("CRC error"), std::string::npos) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
        }
    });
}

// nifticlib prints "** ERROR: nifti_convert_n1hdr2nim: bad dim[0]" whatever its debug level.
TEST(LibraryChatter, ANiftiWithABadHeaderIsAQuietError) {
    test::TempDir dir;
    std::vector<unsigned char> junk(400, 0xff);
    junk[0] = 0x5c, junk[1] = 0x01, junk[2] = 0, junk[3] = 0;  // sizeof_hdr 348, the rest garbage
    test::write_file(dir.file("junk.nii"), junk);
    expect_silent("a NIfTI with a bad header", [&] { test::expect_load_error(dir.file("junk.nii"), {"NIfTI"}); });
}

// teem warns "finished reading raw data, but file not at EOF" once per detached file.
TEST(LibraryChatter, NrrdDataFilesLongerThanTheirSlicesLoadQuietly) {
    test::TempDir dir;
    test::write_file(dir.file("d0.raw"), std::vector<unsigned char>(64, 1));
    test::write_file(dir.file("d1.raw"), std::vector<unsigned char>(64, 2));
    test::write_file(dir.file("v.nhdr"), "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4 2\nencoding: raw\n"
                                         "data file: d%d.raw 0 1 1 2\n");
    expect_silent("a NRRD with long data files", [&] { EXPECT_EQ(load_volume(dir.file("v.nhdr"))->dims().z, 2); });
}

}  // namespace
}  // namespace vs
