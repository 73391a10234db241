// MetaImage: round trips through a tiny writer (.mha LOCAL, .mhd + .raw/.zraw, both byte
// orders, every type, HeaderSize), and the header/data errors the hand parser must catch.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/load_volume.h"
#include "format_writer_helpers.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::Grid;
using test::offset_for;
using test::write_metaimage;
using test::header_text;

TEST(MetaImageRoundTrip, EveryTypeOrderCompressionAndLayout) {
    test::TempDir dir;
    const Grid grid;
    test::for_each_metaimage(dir, grid, [&](const std::string& path, ScalarType type) {
        SCOPED_TRACE(path);
        const VolumePtr volume = load_volume(path);
        EXPECT_EQ(volume->source_type(), type);
        EXPECT_EQ(volume->spacing(), glm::dvec3(0.5, 0.75, 3));
        test::expect_grid(*volume, grid, offset_for(type));
    });
}

TEST(MetaImageRoundTrip, HeaderSizeSkipsAndMinusOneMeansAtTheEnd) {
    test::TempDir dir;
    const Grid grid;
    auto data = test::encode_samples(grid.values(), ScalarType::u16, false);
    data.insert(data.begin(), 32, 0xEE);
    test::write_file(dir.file("skip.raw"), data);
    for (const char* size : {"32", "-1"}) {
        const std::string path = dir.file(std::string("skip") + size + ".mhd");
        test::write_file(path, "NDims = 3\nDimSize = 5 4 3\nElementType = MET_USHORT\nHeaderSize = " +
                                   std::string(size) + "\nElementDataFile = skip.raw\n");
        test::expect_grid(*load_volume(path), grid);
    }
}

std::string local_header(const std::string& fields) { return "NDims = 3\n" + fields + "ElementDataFile = LOCAL\n"; }

TEST(MetaImageBadInput, MissingAndMalformedKeys) {
    test::TempDir dir;
    const std::pair<std::string, std::vector<std::string>> cases[] = {
        {local_header("ElementType = MET_UCHAR\n"), {"no DimSize"}},
        {local_header("DimSize = 2 2 2\n"), {"no ElementType"}},
        {local_header("DimSize = 2 2\nElementType = MET_UCHAR\n"), {"DimSize needs 3 values"}},
        {local_header("DimSize = 2 x 2\nElementType = MET_UCHAR\n"), {"\"x\", not a number"}},
        {local_header("DimSize = 2 2 2\nElementType = MET_COMPLEX\n"), {"unsupported MetaImage ElementType \"MET_COMPLEX\""}},
        {local_header("DimSize = 2 2 2\nElementType = MET_UCHAR\nElementNumberOfChannels = 3\n"), {"3 channels"}},
        {local_header("DimSize = 2 2 2\nElementType = MET_UCHAR\nElementSpacing = 1 -1 1\n"), {"ElementSpacing must be positive"}},
        {local_header("DimSize = 2 2 2\nElementType = MET_UCHAR\nCompressedData = maybe\n"), {"True or False"}},
        {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n", {"no ElementDataFile"}},
        {"NDims = 3\nthis line has no equals sign\n", {"has no '='"}},
        {local_header("DimSize = 2 2 2\nElementType = MET_UCHAR\nObjectType = Mesh\n"), {"ObjectType \"Mesh\""}},
        {"NDims = 5\nDimSize = 2 2 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", {"NDims 5"}},
        {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = slice%03d.raw 1 2 1\n", {"patterns are not supported"}},
        {local_header("DimSize = 2 2 2\nElementType = MET_UCHAR\nDimSize = 4 4 4\n"), {"gives DimSize twice"}},
        {local_header("DimSize = 2 2 2\nElementType = MET_UCHAR\nOffset = 0 0 0\nOffset = 9 9 9\n"), {"gives Offset twice"}},
    };
    int n = 0;
    for (const auto& [text, parts] : cases) {
        const std::string path = dir.file("case" + std::to_string(n++) + ".mha");
        test::write_file(path, text + std::string(8, '\0'));
        SCOPED_TRACE(text);
        test::expect_load_error(path, parts);
    }
}

TEST(MetaImageBadInput, ZeroAndOverflowingDimensions) {
    test::TempDir dir;
    const std::string zero = dir.file("zero.mha");
    test::write_file(zero, local_header("DimSize = 2 0 2\nElementType = MET_UCHAR\n"));
    test::expect_load_error(zero, {"must all be positive"});
    const std::string huge = dir.file("huge.mha");
    test::write_file(huge, local_header("DimSize = 2147483648 2147483648 2147483648\nElementType = MET_UCHAR\n"));
    test::expect_load_error(huge, {"exceed the limit"});
    const std::string digits = dir.file("digits.mha");
    test::write_file(digits, local_header("DimSize = 99999999999999999999999 1 1\nElementType = MET_UCHAR\n"));
    test::expect_load_error(digits, {"not a number"});
}

TEST(MetaImageBadInput, DataSizeDisagreesWithHeader) {
    test::TempDir dir;
    const Grid grid;
    const std::string path = write_metaimage(dir, "short", grid, ScalarType::u16, 0, false, false, true);
    auto data = test::read_file(dir.file("short.raw"));
    data.resize(data.size() - 2);
    test::write_file(dir.file("short.raw"), data);
    test::expect_load_error(path, {"short.raw", "sizes disagree", "needs 120 bytes", "holds 118"});
}

TEST(MetaImageBadInput, MissingDataFile) {
    test::TempDir dir;
    const std::string path = write_metaimage(dir, "lost", Grid{}, ScalarType::u8, 0, false, false, true);
    std::filesystem::remove(dir.file("lost.raw"));
    test::expect_load_error(path, {"lost.raw", "does not exist"});
}

TEST(MetaImageBadInput, CorruptAndTruncatedZlib) {
    test::TempDir dir;
    Grid grid;
    grid.nx = grid.ny = grid.nz = 24;
    const std::string path = write_metaimage(dir, "z", grid, ScalarType::f32, 0, false, true, true);
    const auto good = test::read_file(dir.file("z.zraw"));
    auto corrupt = good;
    for (std::size_t n = 2; n < corrupt.size(); n += 3) corrupt[n] ^= 0xFF;
    test::write_file(dir.file("z.zraw"), corrupt);
    test::expect_load_error(path, {"z.zraw", "corrupt compressed data"});
    auto cut = good;
    cut.resize(cut.size() / 2);
    test::write_file(dir.file("z.zraw"), cut);
    test::expect_load_error(path, {"z.zraw", "truncated"});
}

TEST(MetaImageBadInput, CompressedStreamLargerThanHeader) {
    test::TempDir dir;
    const Grid grid;
    const auto raw = test::encode_samples(grid.values(), ScalarType::u8, false);
    auto more = raw;
    more.insert(more.end(), raw.begin(), raw.end());
    test::write_file(dir.file("long.zraw"), test::compress(more, false));
    const std::string path = dir.file("long.mhd");
    test::write_file(path, header_text(grid, ScalarType::u8, false, true, "long.zraw"));
    test::expect_load_error(path, {"sizes disagree"});
}

TEST(MetaImageBadInput, DataFileMustBeARegularFile) {
    test::TempDir dir;
    const std::string path = dir.file("dev.mhd");
    test::write_file(path, "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = /dev/zero\n");
    test::expect_load_error(path, {"/dev/zero", "not a regular file"});
}

}  // namespace
}  // namespace vs
