// Damaged DICOM files and inconsistent series: each is refused with one error naming the file,
// never an abort inside GDCM, a silently dropped slice or a silently skewed grid.
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageReader.h>
#include <gdcmImageWriter.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "core/io/load_volume.h"
#include "dicom_slice_writer.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::SliceSpec;
using test::write_slice;

std::vector<double> ramp(int count) {
    std::vector<double> values;
    for (int n = 0; n < count; ++n) values.push_back(n % 97);
    return values;
}

SliceSpec square_slice(const std::string& uid) {
    SliceSpec spec;
    spec.columns = spec.rows = 16;
    spec.series_uid = uid;
    return spec;
}

// Where the top-level PixelData element (explicit VR little endian) starts.
std::size_t pixel_data_offset(const std::vector<unsigned char>& bytes) {
    const unsigned char tag[] = {0xe0, 0x7f, 0x10, 0x00, 'O'};
    const auto it = std::search(bytes.begin(), bytes.end(), std::begin(tag), std::end(tag));
    EXPECT_NE(it, bytes.end());
    return std::size_t(it - bytes.begin());
}

// Loads `path` expecting either a volume or a VolumeLoadError naming `name`; anything else
// (another exception, or the abort this guards against) fails the test.
void expect_volume_or_refusal(const std::string& path, const std::string& name, const std::string& what) {
    try {
        load_volume(path);
    } catch (const VolumeLoadError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(name), std::string::npos) << what << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << what << ": " << message;
    }
}

TEST(DicomDamage, EveryTruncationOfTheHeaderIsRefusedNamingTheFile) {
    test::TempDir dir;
    const std::string good = dir.file("good.dcm");
    write_slice(good, square_slice(test::new_series_uid()), ramp(256));
    const std::vector<unsigned char> bytes = test::read_file(good);
    ASSERT_GT(bytes.size(), 900u);
    const std::string cut = dir.file("cut.dcm");
    for (std::size_t size = 128; size <= 900; ++size) {
        test::write_file(cut, std::vector<unsigned char>(bytes.begin(), bytes.begin() + std::ptrdiff_t(size)));
        test::expect_load_error(cut, {"cut.dcm"});
    }
}

TEST(DicomDamage, AFolderHoldingATruncatedSliceIsRefusedNamingIt) {
    test::TempDir dir;
    const std::string uid = test::new_series_uid();
    write_slice(dir.file("a.dcm"), square_slice(uid), ramp(256));
    SliceSpec second = square_slice(uid);
    second.position = {0, 0, 1};
    write_slice(dir.file("b.dcm"), second, ramp(256));
    std::vector<unsigned char> bytes = test::read_file(dir.file("b.dcm"));
    bytes.resize(300);
    test::write_file(dir.file("b.dcm"), bytes);
    test::expect_load_error(dir.path().string(), {"b.dcm", "damaged DICOM header"});
}

TEST(DicomDamage, SeededRandomHeaderMutationsNeverAbort) {
    test::TempDir dir;
    const std::string good = dir.file("good.dcm");
    write_slice(good, square_slice(test::new_series_uid()), ramp(256));
    const std::vector<unsigned char> bytes = test::read_file(good);
    const std::size_t header = pixel_data_offset(bytes) + 12;
    std::mt19937 random(35);
    const std::string mutated = dir.file("mutated.dcm");
    for (int round = 0; round < 400; ++round) {
        test::write_file(mutated, test::with_random_bytes(bytes, 3, 128, header - 1, random));
        expect_volume_or_refusal(mutated, "mutated.dcm", "round " + std::to_string(round));
    }
}

TEST(DicomDamage, AHugePixelDataLengthIsRefusedBeforeAllocating) {
    test::TempDir dir;
    const std::string file = dir.file("huge.dcm");
    write_slice(file, square_slice(test::new_series_uid()), ramp(256));
    std::vector<unsigned char> bytes = test::read_file(file);
    const std::size_t at = pixel_data_offset(bytes) + 8;  // tag, "OW", two reserved bytes
    const unsigned char length[] = {0xf0, 0xff, 0xff, 0xff};
    std::copy(std::begin(length), std::end(length), bytes.begin() + std::ptrdiff_t(at));
    test::write_file(file, bytes);
    const auto start = std::chrono::steady_clock::now();
    test::expect_load_error(file, {"huge.dcm", "(7FE0,0010)", "claims 4294967280 bytes"});
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

// `file` rewritten with its pixels RLE-compressed, as GDCM encapsulates them.
void compress_rle(const std::string& file) {
    gdcm::ImageReader reader;
    reader.SetFileName(file.c_str());
    ASSERT_TRUE(reader.Read());
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(gdcm::TransferSyntax::RLELossless);
    change.SetInput(reader.GetImage());
    ASSERT_TRUE(change.Change());
    gdcm::ImageWriter writer;
    writer.SetFile(reader.GetFile());
    writer.SetImage(change.GetOutput());
    writer.SetFileName(file.c_str());
    ASSERT_TRUE(writer.Write());
}

TEST(DicomDamage, ACompressedSliceClaimingHugeRowsAndColumnsIsRefusedBeforeAllocating) {
    test::TempDir dir;
    const std::string file = dir.file("rle.dcm");
    write_slice(file, square_slice(test::new_series_uid()), ramp(256));
    compress_rle(file);
    std::vector<unsigned char> bytes = test::read_file(file);
    for (const unsigned char element : {0x10, 0x11}) {  // Rows, Columns: US, length 2
        const unsigned char tag[] = {0x28, 0x00, element, 0x00, 'U', 'S', 0x02, 0x00};
        const auto it = std::search(bytes.begin(), bytes.end(), std::begin(tag), std::end(tag));
        ASSERT_NE(it, bytes.end());
        it[8] = it[9] = 0xff;
    }
    test::write_file(file, bytes);
    const auto start = std::chrono::steady_clock::now();
    test::expect_load_error(file, {"rle.dcm", "claims 8589672450 bytes of pixels", "compressed file holds"});
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

// Three slices of one series at z = 0, 1, 2 with `change` applied to the last one.
template <class Change>
void write_three(const test::TempDir& dir, Change change) {
    const std::string uid = test::new_series_uid();
    for (int k = 0; k < 3; ++k) {
        SliceSpec spec = square_slice(uid);
        spec.position = {0, 0, double(k)};
        if (k == 2) change(spec);
        write_slice(dir.file("s" + std::to_string(k) + ".dcm"), spec, ramp(256));
    }
}

TEST(DicomGeometry, ATiltedGantryIsRefusedWithTheAngle) {
    test::TempDir dir;
    const std::string uid = test::new_series_uid();
    const double tilt = 20.0 * 3.14159265358979 / 180.0;
    for (int k = 0; k < 3; ++k) {
        SliceSpec spec = square_slice(uid);
        spec.position = {0, std::sin(tilt) * k, std::cos(tilt) * k};
        write_slice(dir.file("s" + std::to_string(k) + ".dcm"), spec, ramp(256));
    }
    test::expect_load_error(dir.path().string(), {"tilted gantry", "20 degrees", "s0.dcm", "s1.dcm"});
}

TEST(DicomGeometry, ALocalizerWithAnotherOrientationIsRefused) {
    test::TempDir dir;
    static const double kSagittal[6] = {0, 1, 0, 0, 0, -1};
    write_three(dir, [](SliceSpec& spec) { spec.cosines = kSagittal; });
    test::expect_load_error(dir.path().string(), {"ImageOrientationPatient", "s2.dcm", "localizer"});
}

TEST(DicomGeometry, SlicesWithAnotherPixelSpacingAreRefused) {
    test::TempDir dir;
    write_three(dir, [](SliceSpec& spec) { spec.column_spacing = 0.9; });
    test::expect_load_error(dir.path().string(), {"PixelSpacing", "s2.dcm", "0.9"});
}

TEST(DicomSeriesDamage, ALastSliceWithoutPixelDataIsRefusedNamingIt) {
    test::TempDir dir;
    write_three(dir, [](SliceSpec&) {});
    std::vector<unsigned char> bytes = test::read_file(dir.file("s2.dcm"));
    bytes.resize(pixel_data_offset(bytes));
    test::write_file(dir.file("s2.dcm"), bytes);
    test::expect_load_error(dir.path().string(), {"s2.dcm", "no PixelData"});
}

TEST(DicomSeriesDamage, AnUnreadableSliceIsRefusedWithTheReason) {
    if (geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
    test::TempDir dir;
    write_three(dir, [](SliceSpec&) {});
    ::chmod(dir.file("s2.dcm").c_str(), 0);
    test::expect_load_error(dir.path().string(), {"s2.dcm", "Permission denied"});
}

TEST(DicomSeriesDamage, ARescaleBeyondFloatRangeIsRefused) {
    test::TempDir dir;
    const std::string file = dir.file("inf.dcm");
    SliceSpec spec = square_slice(test::new_series_uid());
    spec.slope = 1e38;
    write_slice(file, spec, ramp(256));
    test::expect_load_error(file, {"inf.dcm", "RescaleSlope", "beyond the float range"});
}

}  // namespace
}  // namespace vs
