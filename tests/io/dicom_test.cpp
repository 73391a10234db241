// DICOM: synthetic series written with GDCM's ImageWriter — sorting along the slice normal,
// rescale, spacing — and the series problems a folder can have.
#include <gdcmAttribute.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io/load_volume.h"
#include "dicom_slice_writer.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using test::Grid;
using test::new_series_uid;
using test::SliceSpec;
using test::write_slice;

std::vector<double> slice_values(const Grid& grid, int k) {
    std::vector<double> out;
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) out.push_back(grid.value(i, j, k));
    return out;
}

// Writes the grid's slices with positions ascending along `normal` but file names in
// the opposite order, so only a position sort recovers the volume.
void write_series(const test::TempDir& dir, const Grid& grid, const SliceSpec& base,
                  const glm::dvec3& normal, double gap) {
    for (int k = 0; k < grid.nz; ++k) {
        SliceSpec spec = base;
        spec.position = base.position + normal * (gap * k);
        write_slice(dir.file("IM" + std::to_string(grid.nz - k) + ".dcm"), spec, slice_values(grid, k));
    }
}

TEST(DicomSeries, SortsByPositionAndAppliesRescale) {
    test::TempDir dir;
    Grid grid;
    grid.nz = 6;
    SliceSpec base;
    base.position = {-10, 20, 30};
    base.slope = 2.0;
    base.intercept = -1024.0;
    base.series_uid = new_series_uid();
    write_series(dir, grid, base, {0, 0, 1}, 2.5);
    const VolumePtr volume = load_volume(dir.path().string());
    EXPECT_EQ(volume->source_type(), ScalarType::i16);
    EXPECT_NEAR(volume->spacing().x, 0.7, 1e-9);
    EXPECT_NEAR(volume->spacing().y, 0.6, 1e-9);
    EXPECT_NEAR(volume->spacing().z, 2.5, 1e-9);
    ASSERT_EQ(volume->dims(), glm::ivec3(5, 4, 6));
    for (int k = 0; k < grid.nz; ++k)
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i)
                ASSERT_FLOAT_EQ(volume->at(i, j, k), float(2.0 * grid.value(i, j, k) - 1024.0))
                    << "voxel " << i << "," << j << "," << k;
}

TEST(DicomSeries, ObliqueSeriesSortsAlongItsNormal) {
    test::TempDir dir;
    Grid grid;
    // Rows along (0,1,0), columns along (0,0,-1): the slice normal is (-1,0,0), so slices
    // further along the normal have *smaller* x — a sort on raw z or x would get it wrong.
    static const double kSagittal[6] = {0, 1, 0, 0, 0, -1};
    SliceSpec base;
    base.cosines = kSagittal;
    base.series_uid = new_series_uid();
    write_series(dir, grid, base, {-1, 0, 0}, 1.25);
    const VolumePtr volume = load_volume(dir.path().string());
    EXPECT_NEAR(volume->spacing().z, 1.25, 1e-9);
    test::expect_grid(*volume, grid);
}

TEST(DicomSeries, SingleFileLoads) {
    test::TempDir dir;
    SliceSpec spec;
    spec.series_uid = new_series_uid();
    Grid grid;
    grid.nz = 1;
    const std::string path = dir.file("one.dcm");
    write_slice(path, spec, slice_values(grid, 0));
    test::expect_grid(*load_volume(path), grid);
}

// MONOCHROME1 shows its lowest value white: the values are mirrored within their range, and a
// note says so.
TEST(DicomSeries, MonochromeOneIsInvertedWithANote) {
    test::TempDir dir;
    Grid grid;
    grid.nz = 3;
    SliceSpec base;
    base.monochrome1 = true;
    base.series_uid = new_series_uid();
    write_series(dir, grid, base, {0, 0, 1}, 1.0);
    const VolumePtr volume = load_volume(dir.path().string());
    double lo = 1e30, hi = -1e30;
    for (double v : grid.values()) lo = std::min(lo, v), hi = std::max(hi, v);
    for (int k = 0; k < grid.nz; ++k)
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i)
                ASSERT_FLOAT_EQ(volume->at(i, j, k), float(lo + hi - grid.value(i, j, k)));
    ASSERT_EQ(volume->notes().size(), 1u);
    EXPECT_NE(volume->notes()[0].find("MONOCHROME1"), std::string::npos);
}

TEST(DicomBadInput, MixedSliceSizes) {
    test::TempDir dir;
    const Grid grid;
    SliceSpec base;
    base.series_uid = new_series_uid();
    write_series(dir, grid, base, {0, 0, 1}, 1.0);
    SliceSpec odd = base;
    odd.columns = 3;
    odd.rows = 3;
    odd.position = {0, 0, 10};
    write_slice(dir.file("IM9.dcm"), odd, std::vector<double>(9, 1.0));
    test::expect_load_error(dir.path().string(), {"mixed DICOM slice sizes", "5x4", "3x3"});
}

TEST(DicomBadInput, TwoSeriesInOneFolder) {
    test::TempDir dir;
    const Grid grid;
    SliceSpec a;
    a.series_uid = new_series_uid();
    write_slice(dir.file("a.dcm"), a, slice_values(grid, 0));
    SliceSpec b;
    b.series_uid = new_series_uid();
    b.position = {0, 0, 5};
    write_slice(dir.file("b.dcm"), b, slice_values(grid, 1));
    test::expect_load_error(dir.path().string(), {"more than one DICOM series"});
}

TEST(DicomBadInput, DuplicatePositions) {
    test::TempDir dir;
    const Grid grid;
    SliceSpec spec;
    spec.series_uid = new_series_uid();
    write_slice(dir.file("a.dcm"), spec, slice_values(grid, 0));
    write_slice(dir.file("b.dcm"), spec, slice_values(grid, 1));
    write_slice(dir.file("c.dcm"), [&] { SliceSpec s = spec; s.position.z = 3; return s; }(),
                slice_values(grid, 2));
    test::expect_load_error(dir.path().string(), {"same position"});
}

TEST(DicomBadInput, FolderWithoutReadableDicom) {
    test::TempDir dir;
    test::write_file(dir.file("broken.dcm"), std::string(300, 'x'));
    test::expect_load_error(dir.path().string(), {"no readable DICOM images"});
    test::expect_load_error(dir.file("broken.dcm"), {"not a readable DICOM image"});
}

TEST(DicomBadInput, TruncatedPixelData) {
    test::TempDir dir;
    SliceSpec spec;
    spec.series_uid = new_series_uid();
    Grid grid;
    grid.nx = grid.ny = 64;
    grid.nz = 1;
    const std::string path = dir.file("cut.dcm");
    write_slice(path, {64, 64, {}, nullptr, 1.0, 0.0, spec.series_uid}, slice_values(grid, 0));
    auto bytes = test::read_file(path);
    bytes.resize(bytes.size() - 4000);
    test::write_file(path, bytes);
    test::expect_load_error(path, {"truncated DICOM pixel data"});
}


// Rewrites a slice without ImagePositionPatient, with an InstanceNumber and, if > 0, a
// SliceThickness: what secondary captures and some exports look like.
void strip_position(const std::string& path, int instance, double thickness) {
    gdcm::Reader reader;
    reader.SetFileName(path.c_str());
    ASSERT_TRUE(reader.Read());
    gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    ds.Remove(gdcm::Tag(0x0020, 0x0032));
    ds.Remove(gdcm::Tag(0x5200, 0x9229));  // the writer's functional groups carry the position too
    ds.Remove(gdcm::Tag(0x5200, 0x9230));
    gdcm::Attribute<0x0020, 0x0013> number;
    number.SetValue(instance);
    ds.Replace(number.GetAsDataElement());
    if (thickness > 0) {
        gdcm::Attribute<0x0018, 0x0050> t;
        t.SetValue(thickness);
        ds.Replace(t.GetAsDataElement());
    }
    gdcm::Writer writer;
    writer.SetFile(reader.GetFile());
    writer.SetFileName(path.c_str());
    ASSERT_TRUE(writer.Write());
}

TEST(DicomBadInput, UnevenSlicePositions) {
    test::TempDir dir;
    Grid grid;
    grid.nz = 8;
    SliceSpec spec;
    spec.series_uid = new_series_uid();
    const double z[] = {0, 1, 2, 3, 10, 11, 12, 30};
    for (int k = 0; k < grid.nz; ++k) {
        spec.position.z = z[k];
        write_slice(dir.file("s" + std::to_string(k) + ".dcm"), spec, slice_values(grid, k));
    }
    test::expect_load_error(dir.path().string(), {"not evenly spaced", "s3.dcm", "s4.dcm", "7 mm"});
}

TEST(DicomBadInput, OneSliceWithoutPosition) {
    test::TempDir dir;
    Grid grid;
    grid.nz = 4;
    SliceSpec base;
    base.series_uid = new_series_uid();
    write_series(dir, grid, base, {0, 0, 1}, 2.0);
    strip_position(dir.file("IM2.dcm"), 3, 0);
    test::expect_load_error(dir.path().string(), {"IM2.dcm", "no ImagePositionPatient"});
}

TEST(DicomSeries, WithoutPositionsSliceThicknessIsTheSpacing) {
    test::TempDir dir;
    Grid grid;
    grid.nz = 4;
    SliceSpec base;
    base.series_uid = new_series_uid();
    for (int k = 0; k < grid.nz; ++k) {
        const std::string path = dir.file("x" + std::to_string(grid.nz - k) + ".dcm");
        write_slice(path, base, slice_values(grid, k));
        strip_position(path, k + 1, 3.0);  // InstanceNumber gives the order
    }
    const VolumePtr volume = load_volume(dir.path().string());
    EXPECT_NEAR(volume->spacing().z, 3.0, 1e-9);
    test::expect_grid(*volume, grid);
}

}  // namespace
}  // namespace vs
