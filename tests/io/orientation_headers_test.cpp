// Known headers read against the format libraries' own readings: teem's space fields, nifticlib's
// sform/qform and nifti_dmat44_to_orientation, GDCM's origin and cosines, ITK's MetaImage letters.
#include <gdcmImageReader.h>
#include <gtest/gtest.h>
#include <nifti2_io.h>
#include <teem/nrrd.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include <glm/geometric.hpp>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"
#include "oriented_fixture_helpers.h"

namespace vs {
namespace {

glm::dvec3 lps(glm::dvec3 ras) { return {-ras.x, -ras.y, ras.z}; }

// nifticlib's orientation codes as the letter each axis points to (L2R points to R).
std::string nifti_letters(const nifti_dmat44& ras) {
    int code[3];
    nifti_dmat44_to_orientation(ras, &code[0], &code[1], &code[2]);
    std::string letters;
    for (int c : code) letters += " RLAPSI"[c];  // NIFTI_L2R = 1 ... NIFTI_S2I = 6
    return letters;
}

// A rotation about z by a, then about x by b (an oblique grid, no axis aligned with the world).
glm::dmat3 oblique(double a, double b) {
    const glm::dmat3 rz(std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1);
    const glm::dmat3 rx(1, 0, 0, 0, std::cos(b), std::sin(b), 0, -std::sin(b), std::cos(b));
    return rx * rz;
}

std::string small_ascii_nrrd(const std::string& space_lines) {
    return "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\n" + space_lines +
           "encoding: ascii\n\n0 1 2 3 4 5 6 7\n";
}

TEST(OrientationHeaders, NrrdRasHeaderMatchesTeemsFieldsInLps) {
    test::TempDir dir;
    const std::string path = dir.file("ras.nhdr");
    test::write_file(path, small_ascii_nrrd("space: right-anterior-superior\n"
                                            "space directions: (0,-1.5,0) (0,0,2) (-0.5,0,0)\n"
                                            "space origin: (10,20,30)\n"));
    const VolumePtr v = load_volume(path);
    Nrrd* teem = nrrdNew();
    ASSERT_EQ(nrrdLoad(teem, path.c_str(), nullptr), 0);
    const PhysicalSpace& s = v->physical_space();
    for (int a = 0; a < 3; ++a) {
        const double* d = teem->axis[a].spaceDirection;
        const glm::dvec3 teem_dir = lps({d[0], d[1], d[2]});
        EXPECT_NEAR(v->spacing()[a], glm::length(teem_dir), 1e-12);
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(s.directions[a][r], teem_dir[r] / glm::length(teem_dir), 1e-12);
    }
    const glm::dvec3 teem_origin = lps({teem->spaceOrigin[0], teem->spaceOrigin[1], teem->spaceOrigin[2]});
    nrrdNuke(teem);
    EXPECT_EQ(s.origin, teem_origin);
    EXPECT_EQ(s.origin, glm::dvec3(-10, -20, 30));
    EXPECT_TRUE(s.anatomical);
    // i runs toward posterior (RAS -y), j superior, k left (RAS -x): nifticlib names it the same.
    nifti_dmat44 ras{};
    ras.m[1][0] = -1.5;
    ras.m[2][1] = 2.0;
    ras.m[0][2] = -0.5;
    ras.m[3][3] = 1.0;
    EXPECT_EQ(orientation_code(s), "PSL");
    EXPECT_EQ(orientation_code(s), nifti_letters(ras));
}

TEST(OrientationHeaders, NrrdWithoutSpaceKeepsTheIdentity) {
    test::TempDir dir;
    const std::string path = dir.file("plain.nhdr");
    test::write_file(path, small_ascii_nrrd("spacings: 1 2 3\n"));
    const VolumePtr v = load_volume(path);
    EXPECT_TRUE(v->physical_space().is_identity());
    EXPECT_FALSE(v->physical_space().anatomical);
    EXPECT_EQ(v->spacing(), glm::dvec3(1, 2, 3));
}

TEST(OrientationHeaders, ShearedNrrdIsRefusedNamingTheFile) {
    test::TempDir dir;
    const std::string path = dir.file("sheared.nhdr");
    test::write_file(path, small_ascii_nrrd("space: left-posterior-superior\n"
                                            "space directions: (1,0,0) (0,1,0) (0,0.2,1)\n"));
    test::expect_load_error(path, {"sheared.nhdr", "sheared", "degrees"});
}

// nifticlib writes an oblique sform; the reader's LPS directions are nifticlib's RAS columns
// with x and y negated, and the orientation letters are nifti_dmat44_to_orientation's.
TEST(OrientationHeaders, NiftiObliqueSformAndQformMatchNifticlib) {
    test::TempDir dir;
    for (const bool qform : {false, true}) {
        test::StoredGrid g;
        g.dims = {4, 3, 2};
        g.spacing = {0.8, 1.1, 2.5};
        g.space.directions = oblique(0.5, -0.35) * glm::dmat3(1, 0, 0, 0, -1, 0, 0, 0, 1);  // and a flip
        g.space.origin = {-12.5, 40.0, 7.25};
        g.values.assign(24, 1.0f);
        const std::string path = dir.file(qform ? "q.nii" : "s.nii");
        test::write_nifti_oriented(path, g, qform);
        nifti_image* nim = nifti_image_read(path.c_str(), 0);
        ASSERT_NE(nim, nullptr);
        const nifti_dmat44 m = qform ? nim->qto_xyz : nim->sto_xyz;
        const VolumePtr v = load_volume(path);
        const PhysicalSpace& s = v->physical_space();
        for (int a = 0; a < 3; ++a) {
            const glm::dvec3 column = lps({m.m[0][a], m.m[1][a], m.m[2][a]});
            EXPECT_NEAR(v->spacing()[a], glm::length(column), 1e-5);
            for (int r = 0; r < 3; ++r) EXPECT_NEAR(s.directions[a][r], column[r] / glm::length(column), 1e-5);
            EXPECT_NEAR(s.origin[a], lps({m.m[0][3], m.m[1][3], m.m[2][3]})[a], 1e-4);
        }
        EXPECT_EQ(orientation_code(s), nifti_letters(m)) << (qform ? "qform" : "sform");
        EXPECT_TRUE(s.anatomical);
        nifti_image_free(nim);
    }
}

TEST(OrientationHeaders, NiftiWithoutCodesKeepsTheIdentity) {
    test::TempDir dir;
    const int64_t dims[8] = {3, 2, 2, 2, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, DT_UINT8, 1);
    const std::string path = dir.file("plain.nii");
    ASSERT_EQ(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
    nim->qform_code = nim->sform_code = 0;
    nim->dx = nim->pixdim[1] = 2.0;
    nifti_image_write(nim);
    nifti_image_free(nim);
    const VolumePtr v = load_volume(path);
    EXPECT_TRUE(v->physical_space().is_identity());
    EXPECT_FALSE(v->physical_space().anatomical);
    EXPECT_EQ(v->spacing().x, 2.0);
}

std::string metaimage(const std::string& geometry_lines) {
    return "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 2 3\n" + geometry_lines +
           "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + std::string(8, '\x01');
}

// ITK writes AnatomicalOrientation in its legacy "from" letters: RAI is the identity in LPS,
// and each letter is the opposite of the one the axis points to.
TEST(OrientationHeaders, MetaImageAnatomicalOrientationIsItksFromConvention) {
    test::TempDir dir;
    const std::pair<const char*, const char*> cases[] = {{"RAI", "LPS"}, {"LPS", "RAI"}, {"RAS", "LPI"}, {"AIR", "PSL"}};
    for (const auto& [itk, ours] : cases) {
        const std::string path = dir.file(std::string(itk) + ".mha");
        test::write_file(path, metaimage(std::string("AnatomicalOrientation = ") + itk + "\n"));
        const VolumePtr v = load_volume(path);
        EXPECT_EQ(orientation_code(v->physical_space()), ours) << itk;
        EXPECT_TRUE(v->physical_space().anatomical) << itk;
    }
    const std::string unknown = dir.file("unknown.mha");
    test::write_file(unknown, metaimage("AnatomicalOrientation = ???\n"));
    EXPECT_FALSE(load_volume(unknown)->physical_space().anatomical);
}

// Letters that name one axis twice are refused saying so, in the file's own letters.
TEST(OrientationHeaders, MetaImageAnatomicalOrientationNamingAnAxisTwiceIsRefused) {
    test::TempDir dir;
    const std::string path = dir.file("arr.mha");
    test::write_file(path, metaimage("AnatomicalOrientation = ARR\n"));
    test::expect_load_error(path, {"AnatomicalOrientation \"ARR\" names the L-R axis twice"});
}

// TransformMatrix holds each axis's direction in turn (ITK's MetaImageIO), and wins over the letters.
TEST(OrientationHeaders, MetaImageTransformMatrixRowsAreAxisDirections) {
    test::TempDir dir;
    const std::string path = dir.file("m.mhd");
    test::write_file(path, metaimage("TransformMatrix = 0 1 0 0 0 1 1 0 0\nOffset = 5 -6 7\nAnatomicalOrientation = RAI\n"));
    const VolumePtr volume_kept = load_volume(path);  // the space is a member: keep the volume
    const PhysicalSpace& s = volume_kept->physical_space();
    EXPECT_EQ(s.directions[0], glm::dvec3(0, 1, 0));
    EXPECT_EQ(s.directions[1], glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.directions[2], glm::dvec3(1, 0, 0));
    EXPECT_EQ(s.origin, glm::dvec3(5, -6, 7));
    EXPECT_EQ(orientation_code(s), "PSL");
}

// A file ITK 5.2 wrote itself (tests/io/fixtures/itk_oriented_writer.cxx, built against Debian's
// libinsighttoolkit5-dev): an axis swap with flips, anisotropic spacing and an offset. ITK's
// TransformIndexToPhysicalPoint put its one bright voxel, index (2, 1, 3), at (1, -21, 32); it
// wrote TransformMatrix "0 -1 0 0 0 1 -1 0 0" and AnatomicalOrientation "PIL".
TEST(OrientationHeaders, MetaImageWrittenByItkPutsItsVoxelWhereItkDoes) {
    const VolumePtr v = load_volume(VSEEDS_SOURCE_DIR "/tests/io/fixtures/itk_oriented.mha");
    ASSERT_EQ(v->dims(), glm::ivec3(3, 4, 5));
    EXPECT_EQ(v->at(2, 1, 3), 255.0f);
    const PhysicalSpace& s = v->physical_space();
    const glm::dvec3 world = s.world_from_grid(glm::dvec3(2, 1, 3) * v->spacing());
    EXPECT_NEAR(glm::length(world - glm::dvec3(1, -21, 32)), 0.0, 1e-9) << world.x << " " << world.y << " " << world.z;
    // ITK's "from" letters PIL name the same grid as our "to" letters ASR.
    EXPECT_EQ(orientation_code(s), "ASR");
    EXPECT_TRUE(s.anatomical);
}

// The series' origin is the ImagePositionPatient GDCM reports for the first slice along the
// normal, its directions GDCM's cosines and their cross product; Modality is kept.
TEST(OrientationHeaders, DicomSeriesMatchesGdcmsFirstSlice) {
    test::TempDir dir;
    test::StoredGrid g = test::store_object(test::storages()[2], {6, 5, 4}, {0.7, 0.6, 1.5});
    g.space.origin += glm::dvec3(-100, 50, 20);
    test::write_dicom_oriented(dir.path().string(), g);
    const VolumePtr v = load_volume(dir.path().string());
    EXPECT_EQ(v->modality(), "CT");
    gdcm::ImageReader first;
    first.SetFileName(dir.file("IM1000.dcm").c_str());  // k = 0
    ASSERT_TRUE(first.Read());
    const double* o = first.GetImage().GetOrigin();
    const double* c = first.GetImage().GetDirectionCosines();
    const PhysicalSpace& s = v->physical_space();
    const glm::dvec3 row(c[0], c[1], c[2]), column(c[3], c[4], c[5]);
    for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(s.origin[r], o[r], 1e-4);
        EXPECT_NEAR(s.directions[0][r], row[r], 1e-6);
        EXPECT_NEAR(s.directions[1][r], column[r], 1e-6);
        EXPECT_NEAR(s.directions[2][r], glm::cross(row, column)[r], 1e-6);
    }
    EXPECT_NEAR(v->spacing().z, g.spacing.z, 1e-6);
    EXPECT_TRUE(s.anatomical);
}

// A synthetic head stored as NIfTI often is (RAS: i toward the right, j anterior, k superior):
// its nose, left ear and crown land where LPS says, with no knowledge of the storage.
TEST(OrientationHeaders, SyntheticHeadStoredRasSitsCorrectlyInLps) {
    test::TempDir dir;
    test::StoredGrid g;
    g.dims = {16, 18, 14};
    g.spacing = {1.0, 1.0, 1.0};
    // RAS identity sform: in LPS, i points right (-x), j anterior (-y), k superior (+z).
    g.space.directions = glm::dmat3(-1, 0, 0, 0, -1, 0, 0, 0, 1);
    g.space.origin = {7.5, 8.5, -6.5};  // centres the head on the world origin
    g.values.assign(std::size_t(16 * 18 * 14), 0.0f);
    auto at = [&](int i, int j, int k) -> float& { return g.values[std::size_t((k * 18 + j) * 16 + i)]; };
    at(8, 16, 7) = 100;  // the nose: high j, anterior
    at(1, 9, 7) = 200;   // an ear at low i: the patient's left, since i runs toward the right
    at(8, 9, 12) = 300;  // the crown: high k
    const std::string path = dir.file("head.nii");
    test::write_nifti_oriented(path, g, false);
    const VolumePtr v = load_volume(path);
    EXPECT_EQ(orientation_code(v->physical_space()), "RAS");
    auto world_of = [&](float value) {
        for (int k = 0; k < v->nz(); ++k)
            for (int j = 0; j < v->ny(); ++j)
                for (int i = 0; i < v->nx(); ++i)
                    if (v->at(i, j, k) == value)
                        return v->physical_space().world_from_grid(glm::dvec3(i, j, k) * v->spacing());
        return glm::dvec3(NAN);
    };
    const glm::dvec3 nose = world_of(100), ear = world_of(200), crown = world_of(300);
    EXPECT_LT(nose.y, -6.0) << "anterior is -y in LPS";
    EXPECT_GT(ear.x, 6.0) << "the patient's left is +x in LPS";
    EXPECT_GT(crown.z, 4.0) << "superior is +z in LPS";
    EXPECT_NEAR(nose.x, -0.5, 1e-9);
}

}  // namespace
}  // namespace vs
