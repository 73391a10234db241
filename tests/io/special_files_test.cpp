// A volume path that is not a regular file with bytes in it is refused at once, naming why:
// an empty file, a FIFO, a device, the kernel's pseudo-files (a read of /proc/kmsg blocks).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "io_test_helpers.h"

namespace vs {
namespace {

TEST(SpecialFiles, AnEmptyFileIsRefusedAsEmptyWhateverItsName) {
    test::TempDir dir;
    for (const char* name : {"empty.nrrd", "empty.nii", "empty"}) {
        test::write_file(dir.file(name), std::string());
        test::expect_load_error(dir.file(name), {name, "the file is empty (0 bytes)"});
    }
}

TEST(SpecialFiles, AFifoAndADeviceAreRefusedWithoutBlocking) {
    test::TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("scan").c_str(), 0600), 0);  // no extension: its bytes would be sniffed
    const auto start = std::chrono::steady_clock::now();
    test::expect_load_error(dir.file("scan"), {"scan", "not a regular file"});
    if (std::filesystem::exists("/dev/zero")) test::expect_load_error("/dev/zero", {"/dev/zero", "not a regular file"});
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(SpecialFiles, TheKernelsPseudoFilesAreRefusedWithoutBlocking) {
    const auto start = std::chrono::steady_clock::now();
    // Readable by anyone: refused as the 0 bytes it says it holds.
    if (std::filesystem::exists("/proc/self/status"))
        test::expect_load_error("/proc/self/status", {"/proc/self/status", "the file is empty (0 bytes)"});
    // Root's alone: refused as empty, or as not readable for anyone else; never read.
    if (std::filesystem::exists("/proc/kmsg")) test::expect_load_error("/proc/kmsg", {"/proc/kmsg"});
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

}  // namespace
}  // namespace vs
