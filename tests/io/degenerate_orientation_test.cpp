// Degenerate directions in a header (a zero axis, two parallel axes) are not a patient
// orientation: the grid is placed unrotated, not anatomical, and a note names the field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/load_volume.h"
#include "dicom_slice_writer.h"
#include "io_test_helpers.h"
#include "oriented_fixture_helpers.h"

namespace vs {
namespace {

// The volume at `path` loads unrotated and not anatomical, with a note naming `field` as degenerate.
void expect_unrotated_with_note(const std::string& path, const std::string& field) {
    SCOPED_TRACE(path);
    const VolumePtr v = load_volume(path);
    EXPECT_FALSE(v->physical_space().anatomical) << "claims a patient orientation from a degenerate " << field;
    EXPECT_EQ(v->physical_space().directions, glm::dmat3(1.0));
    bool noted = false;
    for (const std::string& note : v->notes())
        noted = noted || (note.find(field + " is degenerate") != std::string::npos && note.find("unrotated") != std::string::npos);
    EXPECT_TRUE(noted) << "no note names " << field;
}

TEST(DegenerateOrientation, NrrdZeroSpaceDirection) {
    test::TempDir dir;
    for (const char* directions : {"(0,0,0) (0,1,0) (0,0,1)", "(1,0,0) (2,0,0) (0,0,1)"}) {
        const std::string path = dir.file("zero.nhdr");
        test::write_file(path, std::string("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nspace: LPS\n"
                                           "space directions: ") + directions + "\nencoding: ascii\n\n0 1 2 3 4 5 6 7\n");
        expect_unrotated_with_note(path, "NRRD space directions");
    }
}

TEST(DegenerateOrientation, NiftiZeroOrSingularSform) {
    test::TempDir dir;
    const glm::dmat3 zero(0.0), singular(1, 0, 0, 0, 0, 0, 0, 0, 1), parallel(1, 0, 0, 1, 0, 0, 0, 0, 1);
    int n = 0;
    for (const glm::dmat3& directions : {zero, singular, parallel}) {
        test::StoredGrid g;
        g.dims = {2, 2, 2};
        g.space.directions = directions;
        g.space.anatomical = true;
        g.values.assign(8, 1.0f);
        const std::string path = dir.file("s" + std::to_string(++n) + ".nii");
        test::write_nifti_oriented(path, g, false);
        expect_unrotated_with_note(path, "NIfTI sform");
    }
}

TEST(DegenerateOrientation, MetaImageZeroTransformMatrix) {
    test::TempDir dir;
    const std::string path = dir.file("zero.mha");
    std::string text = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                       "TransformMatrix = 0 0 0 0 0 0 0 0 0\nElementDataFile = LOCAL\n";
    text += std::string(8, '\1');
    test::write_file(path, text);
    expect_unrotated_with_note(path, "TransformMatrix");
}

TEST(DegenerateOrientation, DicomZeroOrParallelImageOrientation) {
    for (const char* cosines : {"0\\0\\0\\0\\0\\0", "1\\0\\0\\1\\0\\0"}) {
        test::TempDir dir;
        test::SliceSpec spec;
        spec.raw_orientation = cosines;
        spec.series_uid = test::new_series_uid();
        for (int k = 0; k < 3; ++k) {
            spec.position = {0, 0, 1.0 * k};
            test::write_slice(dir.file("IM" + std::to_string(k) + ".dcm"), spec, std::vector<double>(20, k));
        }
        expect_unrotated_with_note(dir.path().string(), "ImageOrientationPatient");
    }
}

// A NaN ImagePositionPatient gives the slice no place: refused as such, not as "same position".
TEST(DegenerateOrientation, DicomNanPositionIsRefusedAsSuch) {
    test::TempDir dir;
    test::SliceSpec spec;
    spec.series_uid = test::new_series_uid();
    for (int k = 0; k < 3; ++k) {
        spec.position = {0, 0, 1.0 * k};
        spec.raw_position = k == 1 ? "0\\0\\NaN" : "";
        test::write_slice(dir.file("IM" + std::to_string(k) + ".dcm"), spec, std::vector<double>(20, k));
    }
    test::expect_load_error(dir.path().string(), {"IM1.dcm", "ImagePositionPatient", "not three finite numbers"});
}

}  // namespace
}  // namespace vs
