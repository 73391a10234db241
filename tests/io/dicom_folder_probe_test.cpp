// Deciding whether a folder is a DICOM series never blocks: not on pseudo-files that call
// themselves regular (/proc/kmsg blocks a plain read), not on FIFOs, and a file without the
// .dcm extension is still recognised by its Part 10 preamble.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "core/io/format_readers.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

TEST(DicomFolderProbe, APart10FileWithoutTheExtensionMakesTheFolderDicomAndAFifoIsPassedOver) {
    test::TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("a_pipe").c_str(), 0600), 0);
    test::write_file(dir.file("notes.txt"), std::string("not an image"));
    EXPECT_FALSE(io::folder_has_dicom(dir.path()));
    std::string part10(128, '\0');
    part10 += "DICM";
    part10 += std::string(64, 'x');
    test::write_file(dir.file("IM0001"), part10);
    EXPECT_TRUE(io::folder_has_dicom(dir.path()));
}

TEST(DicomFolderProbe, TheKernelsPseudoFilesAreNotReadAsIfTheyWereData) {
    if (!std::filesystem::exists("/proc/kmsg")) GTEST_SKIP() << "no /proc/kmsg on this machine";
    const auto start = std::chrono::steady_clock::now();
    EXPECT_FALSE(io::folder_has_dicom("/proc"));  // a blocking read of /proc/kmsg would hang here
    EXPECT_FALSE(io::folder_has_dicom("/sys/kernel"));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

}  // namespace
}  // namespace vs
