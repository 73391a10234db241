// MappedFile: byte ranges, the size check before mapping, and files shrunk or replaced under a live map.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <numeric>
#include <vector>

#include "core/util/mapped_file.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::TempDir;

std::vector<unsigned char> counting_bytes(std::size_t n, unsigned start = 1) {
    std::vector<unsigned char> bytes(n);
    for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<unsigned char>((i + start) % 251 + 1);  // never 0
    return bytes;
}

// Reads through a volatile pointer so the compiler cannot skip or reorder the loads that fault.
unsigned char read_byte(const MappedFile& map, std::size_t i) {
    return static_cast<const volatile unsigned char*>(map.data())[i];
}

std::size_t page_size() { return std::size_t(sysconf(_SC_PAGESIZE)); }

TEST(MappedFile, MapsAnUnalignedRange) {
    TempDir dir;
    const auto bytes = counting_bytes(3 * page_size() + 123);
    test::write_file(dir.file("a.bin"), bytes);
    const std::uint64_t offset = page_size() + 17;  // not page-aligned: the pointer is adjusted
    const auto map = MappedFile::open(dir.file("a.bin"), offset, 1000);
    ASSERT_EQ(map->size(), 1000u);
    for (std::size_t i = 0; i < 1000; ++i) ASSERT_EQ(read_byte(*map, i), bytes[offset + i]) << i;
    EXPECT_FALSE(map->damaged());
    EXPECT_FALSE(map->changed_on_disk());
}

TEST(MappedFile, MapsAWholeFileAndASingleByte) {
    TempDir dir;
    test::write_file(dir.file("one.bin"), std::vector<unsigned char>{42});
    const auto map = MappedFile::open(dir.file("one.bin"));
    ASSERT_EQ(map->size(), 1u);
    EXPECT_EQ(read_byte(*map, 0), 42);
}

TEST(MappedFile, ShortFileIsRefusedBeforeMappingNamingBothSizes) {
    TempDir dir;
    test::write_file(dir.file("short.bin"), counting_bytes(100));
    try {
        MappedFile::open(dir.file("short.bin"), 10, 200);
        FAIL() << "a short file was mapped";
    } catch (const MappedFileError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("short.bin"), std::string::npos) << message;
        EXPECT_NE(message.find("200 bytes from byte 10"), std::string::npos) << message;
        EXPECT_NE(message.find("holds 100 bytes"), std::string::npos) << message;
        EXPECT_EQ(e.problem().find("short.bin"), std::string::npos) << "problem() leaves the file out";
    }
}

TEST(MappedFile, MissingEmptyAndNonRegularFilesAreClearErrors) {
    TempDir dir;
    EXPECT_THROW(MappedFile::open(dir.file("absent.bin")), MappedFileError);
    test::write_file(dir.file("empty.bin"), std::vector<unsigned char>{});
    EXPECT_THROW(MappedFile::open(dir.file("empty.bin")), MappedFileError);
    EXPECT_THROW(MappedFile::open(dir.path().string(), 0, 1), MappedFileError);
}

TEST(MappedFile, ContainingFindsTheLiveMapOnly) {
    TempDir dir;
    test::write_file(dir.file("a.bin"), counting_bytes(5000));
    auto map = MappedFile::open(dir.file("a.bin"), 100, 4000);
    const auto* inside = static_cast<const unsigned char*>(map->data()) + 3999;
    EXPECT_EQ(MappedFile::containing(inside), map);
    int elsewhere = 0;
    EXPECT_EQ(MappedFile::containing(&elsewhere), nullptr);
    const void* first = map->data();
    map.reset();
    EXPECT_EQ(MappedFile::containing(first), nullptr) << "an unmapped range must not be found";
}

// Truncating a file in place under a live map: reads past the new end would raise SIGBUS; the
// handler turns them into zeros and marks the map damaged, in this very process.
TEST(MappedFile, FileTruncatedUnderTheMapReadsZerosAndIsDamaged) {
    TempDir dir;
    const std::string path = dir.file("shrinks.bin");
    const auto bytes = counting_bytes(4 * page_size());
    test::write_file(path, bytes);
    const auto map = MappedFile::open(path);
    EXPECT_EQ(read_byte(*map, 3 * page_size()), bytes[3 * page_size()]);  // page now resident
    std::filesystem::resize_file(path, page_size() + 10);
    // Within the first page the data is still the file's.
    EXPECT_EQ(read_byte(*map, 5), bytes[5]);
    EXPECT_FALSE(map->damaged());
    // Past the new end: zeros, no crash. A file page already resident is dropped by the
    // truncation too, so the page read before also reads zero now.
    EXPECT_EQ(read_byte(*map, 2 * page_size() + 1), 0);
    EXPECT_TRUE(map->damaged());
    EXPECT_EQ(read_byte(*map, 4 * page_size() - 1), 0);
    EXPECT_EQ(read_byte(*map, 3 * page_size()), 0);
    const auto change = map->changed_on_disk();
    ASSERT_TRUE(change);
    EXPECT_NE(change->find("shrinks.bin"), std::string::npos) << *change;
    EXPECT_NE(change->find("reload"), std::string::npos) << *change;
}

// Truncated with no read past the new end (a render from copies such as the gradient cells):
// not damaged, and still reported as shrunk rather than merely changed.
TEST(MappedFile, FileTruncatedButNotReadPastItsEndSaysItShrank) {
    TempDir dir;
    const std::string path = dir.file("shorter.bin");
    test::write_file(path, counting_bytes(4 * page_size()));
    const auto map = MappedFile::open(path);
    std::filesystem::resize_file(path, page_size());
    EXPECT_FALSE(map->damaged());
    const auto change = map->changed_on_disk();
    ASSERT_TRUE(change);
    EXPECT_NE(change->find("shorter.bin shrank on disk"), std::string::npos) << *change;
}

TEST(MappedFile, FileReplacedByRenameKeepsTheOldData) {
    TempDir dir;
    const std::string path = dir.file("replaced.bin");
    const auto old_bytes = counting_bytes(3 * page_size(), 1);
    test::write_file(path, old_bytes);
    const auto map = MappedFile::open(path);
    // A new, shorter file renamed over the old one (how editors and atomic writers replace).
    test::write_file(dir.file("new.bin"), std::vector<unsigned char>(100, 7));
    std::filesystem::rename(dir.file("new.bin"), path);
    for (std::size_t i = 0; i < old_bytes.size(); i += 997) ASSERT_EQ(read_byte(*map, i), old_bytes[i]) << i;
    EXPECT_FALSE(map->damaged());
    const auto change = map->changed_on_disk();
    ASSERT_TRUE(change);
    EXPECT_NE(change->find("replaced"), std::string::npos) << *change;
}

TEST(MappedFile, ModifiedOrRemovedFileIsReported) {
    TempDir dir;
    const std::string path = dir.file("m.bin");
    test::write_file(path, counting_bytes(100));
    const auto map = MappedFile::open(path);
    std::filesystem::resize_file(path, 200);  // grew: nothing mapped is lost, but it changed
    EXPECT_FALSE(map->damaged());
    ASSERT_TRUE(map->changed_on_disk());
    std::filesystem::remove(path);
    const auto change = map->changed_on_disk();
    ASSERT_TRUE(change);
    EXPECT_NE(change->find("removed"), std::string::npos) << *change;
}

}  // namespace
}  // namespace vs
