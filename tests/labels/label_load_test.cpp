// Label maps onto a scan: same grid as is, other grids through physical space, refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <utility>
#include <limits>

#include <glm/geometric.hpp>

#include "core/labels/label_load.h"
#include "core/labels/label_resample.h"
#include "io_test_helpers.h"
#include "label_fixture_helpers.h"

namespace vs {
namespace {

using test::Ball;
using test::StoredGrid;


// A label map on the scan's own grid holding `values` (which must have the scan's voxel count).
StoredGrid labels_on_scan(std::vector<float> values) {
    StoredGrid g = test::label_scan_grid();
    g.values = std::move(values);
    return g;
}

void expect_label_error(const std::string& path, const Volume& scan, const std::vector<std::string>& parts) {
    SCOPED_TRACE(path);
    test::expect_label_error([&] { load_label_volume(path, scan); }, parts);
}

TEST(LabelLoad, SameGridTakenAsItIs) {
    test::TempDir dir;
    const VolumePtr scan = test::scan_volume(test::label_scan_grid());
    std::vector<float> values(scan->voxel_count());
    for (std::size_t n = 0; n < values.size(); ++n) values[n] = float((n * 7) % 13);
    const std::string path = dir.file("same.nrrd");
    test::write_nrrd_oriented(path, labels_on_scan(values), "RAS", ScalarType::u8);
    const LabelVolume map = load_label_volume(path, *scan);
    EXPECT_EQ(map.dims(), scan->dims());
    EXPECT_EQ(map.type(), StorageType::u8);
    EXPECT_EQ(map.name(), "same.nrrd");
    for (std::size_t n = 0; n < values.size(); ++n) ASSERT_EQ(map.at(n), std::uint16_t(values[n])) << "voxel " << n;
    EXPECT_EQ(map.present(), (std::vector<std::uint16_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
    for (const std::string& note : map.notes()) EXPECT_EQ(note.find("resampled"), std::string::npos) << note;
}

TEST(LabelLoad, KeepsTheNarrowestWidthThatHoldsTheLabels) {
    test::TempDir dir;
    const VolumePtr scan = test::scan_volume(test::label_scan_grid());
    std::vector<float> values(scan->voxel_count(), 0.0f);
    values[5] = 200.0f;
    const std::string small = dir.file("small.nii.gz");
    test::write_nifti_oriented(small, labels_on_scan(values), false, ScalarType::u16);
    EXPECT_EQ(load_label_volume(small, *scan).type(), StorageType::u8);
    values[6] = 65535.0f;
    const std::string wide = dir.file("wide.nii.gz");
    test::write_nifti_oriented(wide, labels_on_scan(values), false, ScalarType::i32);
    const LabelVolume map = load_label_volume(wide, *scan);
    EXPECT_EQ(map.type(), StorageType::u16);
    EXPECT_EQ(map.at(5), 200);
    EXPECT_EQ(map.at(6), 65535);
    EXPECT_EQ(map.present(), (std::vector<std::uint16_t>{200, 65535}));
    // Float files holding integers are label maps too.
    const std::string floats = dir.file("floats.nii");
    test::write_nifti_oriented(floats, labels_on_scan(values), true, ScalarType::f64);
    EXPECT_EQ(load_label_volume(floats, *scan).at(6), 65535);
}

// One ball, labelled on grids that are flipped, permuted, rotated and differently spaced, lands
// on the scan's voxels where the analytic ball is, except within the label grid's half-diagonal
// of the sphere (where nearest-neighbour may pick either side), and agrees there with the same
// ball labelled on the scan's own grid.
TEST(LabelLoad, BallOnOtherGridsLandsOnTheScansVoxels) {
    const Ball ball;
    const StoredGrid scan_g = test::label_scan_grid();
    const VolumePtr scan = test::scan_volume(scan_g);
    test::TempDir dir;
    const std::string on_scan_path = dir.file("on_scan.nrrd");
    test::write_nrrd_oriented(on_scan_path, test::with_ball(scan_g, ball, 1.0f), "LPS", ScalarType::u8);
    const LabelVolume on_scan = load_label_volume(on_scan_path, *scan);

    glm::dmat3 permuted;  // i toward -y, j toward +z, k toward -x: right-handed, every axis moved
    permuted[0] = {0, -1, 0};
    permuted[1] = {0, 0, 1};
    permuted[2] = {-1, 0, 0};
    glm::dmat3 mirrored(1.0);  // z reversed alone: a left-handed grid
    mirrored[2] = {0, 0, -1};
    const glm::dmat3 oblique = test::rotation({1.0, 2.0, 0.5}, 33.0);
    const glm::dvec3 s_oblique(0.9, 0.75, 1.3);
    const glm::ivec3 n_oblique(27, 31, 19);
    struct Case {
        const char* name;
        StoredGrid grid;
        bool right_handed;  // DICOM slices can only stack along the cross product of their axes
    };
    const std::vector<Case> cases = {
        {"permuted", test::placed_grid({29, 33, 21}, {0.8, 0.7, 1.1}, permuted, {40.0, 27.0, 5.0}), true},
        {"mirrored", test::placed_grid({24, 20, 23}, {1.0, 1.2, 1.0}, mirrored, {17.0, 4.0, 28.0}), false},
        {"oblique",
         test::placed_grid(n_oblique, s_oblique, oblique,
                           ball.centre - oblique * (glm::dvec3(n_oblique - 1) * s_oblique * 0.5)),
         true},
    };
    for (const Case& c : cases) {
        const StoredGrid labelled = test::with_ball(c.grid, ball, 300.0f);  // 300: held at 16 bits
        const double shell = 0.5 * glm::length(c.grid.spacing) + 1e-9;
        // Each writer and the name its file gets (a DICOM series is a folder).
        const std::vector<std::pair<std::string, std::string>> writers = {
            {"nrrd LPS", "lps.nrrd"},      {"nrrd RAS", "ras.nrrd"},          {"nifti sform", "sform.nii.gz"},
            {"nifti qform", "qform.nii.gz"}, {"metaimage", "meta.mha"}, {"dicom", "dicom"}};
        for (const auto& [w, file] : writers) {
            SCOPED_TRACE(std::string(c.name) + ", " + w);
            const std::string path = dir.file(std::string(c.name) + "-" + file);
            if (w.rfind("nrrd", 0) == 0) {
                test::write_nrrd_oriented(path, labelled, w == "nrrd RAS" ? "RAS" : "LPS", ScalarType::u16);
            } else if (w.rfind("nifti", 0) == 0) {
                test::write_nifti_oriented(path, labelled, w == "nifti qform", ScalarType::i16);
            } else if (w == "metaimage") {
                test::write_metaimage_oriented(path, labelled);  // float samples holding integers
            } else {
                if (!c.right_handed) continue;
                std::filesystem::create_directories(path);
                test::write_dicom_oriented(path, labelled);
            }
            const LabelVolume map = load_label_volume(path, *scan);
            ASSERT_EQ(map.dims(), scan->dims());
            EXPECT_EQ(map.type(), StorageType::u16);
            bool noted = false;
            for (const std::string& note : map.notes()) noted |= note.find("resampled") != std::string::npos;
            EXPECT_TRUE(noted);
            std::size_t inside = 0, wrong = 0, in_shell_disagreements = 0;
            std::size_t n = 0;
            for (int k = 0; k < scan->nz(); ++k)
                for (int j = 0; j < scan->ny(); ++j)
                    for (int i = 0; i < scan->nx(); ++i, ++n) {
                        const double d = glm::length(test::voxel_world(scan_g, {i, j, k}) - ball.centre);
                        const std::uint16_t got = map.at(n);
                        const bool expect_in = on_scan.at(n) == 1;
                        if (d < ball.radius - shell) {
                            ++inside;
                            wrong += got != 300;
                        } else if (d > ball.radius + shell) {
                            wrong += got != 0;
                        } else {
                            wrong += got != 0 && got != 300;
                            in_shell_disagreements += (got == 300) != expect_in;
                        }
                        if (std::fabs(d - ball.radius) > shell) wrong += (got == 300) != expect_in;
                    }
            EXPECT_GT(inside, 1000u);
            EXPECT_EQ(wrong, 0u);
            // The shell is where the two grids may round differently; most of it still agrees.
            EXPECT_LT(in_shell_disagreements, inside / 4);
        }
    }
}

TEST(LabelLoad, LabelMapBesideTheScanIsRefused) {
    test::TempDir dir;
    const VolumePtr scan = test::scan_volume(test::label_scan_grid());
    const std::string path = dir.file("far.nrrd");
    test::write_nrrd_oriented(path, test::with_ball(test::placed_grid({10, 10, 10}, glm::dvec3(1.0), glm::dmat3(1.0),
                                                                      {500.0, 0.0, 0.0}),
                                                    Ball{{505.0, 5.0, 5.0}, 3.0}, 1.0f),
                              "LPS", ScalarType::u8);
    expect_label_error(path, *scan, {path, "does not overlap the scan"});
    // Touching by less than half a voxel is no overlap either: no scan voxel centre falls inside.
    const std::string near = dir.file("near.nrrd");
    test::write_nrrd_oriented(near, test::placed_grid({4, 4, 4}, glm::dvec3(1.0), glm::dmat3(1.0), {49.6, 0.0, 5.0}),
                              "LPS", ScalarType::u8);
    expect_label_error(near, *scan, {near, "does not overlap"});
}

TEST(LabelLoad, ValuesThatAreNotLabelsAreRefused) {
    test::TempDir dir;
    const VolumePtr scan = test::scan_volume(test::label_scan_grid());
    const std::size_t at_1_2_3 = std::size_t(scan->index(1, 2, 3));
    const auto write_with = [&](const std::string& name, float value, ScalarType type) {
        std::vector<float> values(scan->voxel_count(), 1.0f);
        values[at_1_2_3] = value;
        const std::string path = dir.file(name);
        test::write_nrrd_oriented(path, labels_on_scan(values), "LPS", type);
        return path;
    };
    const std::string fraction = write_with("fraction.nrrd", 2.5f, ScalarType::f32);
    expect_label_error(fraction, *scan, {fraction, "voxel (1, 2, 3)", "2.5", "not an integer"});
    const std::string negative = write_with("negative.nrrd", -3.0f, ScalarType::i16);
    expect_label_error(negative, *scan, {negative, "voxel (1, 2, 3)", "negative label -3"});
    const std::string huge = write_with("huge.nrrd", 70000.0f, ScalarType::u32);
    expect_label_error(huge, *scan, {huge, "voxel (1, 2, 3)", "label 70000", "huge label count"});
    const std::string nan = write_with("nan.nrrd", std::numeric_limits<float>::quiet_NaN(), ScalarType::f32);
    expect_label_error(nan, *scan, {nan, "not finite"});
    expect_label_error(dir.file("absent.nrrd"), *scan, {dir.file("absent.nrrd")});
}

TEST(LabelLoad, ACancelledResamplingSaysSo) {
    const VolumePtr scan = test::scan_volume(test::label_scan_grid());
    const VolumePtr other = test::scan_volume(test::placed_grid({8, 8, 8}, glm::dvec3(2.0), glm::dmat3(1.0), {20, 0, 5}));
    const VoxelStorage labels = VoxelStorage::allocate(StorageType::u8, other->voxel_count());
    const std::atomic<bool> cancel{true};
    EXPECT_TRUE(resample_labels(labels, *other, *scan, &cancel).cancelled);
    EXPECT_FALSE(resample_labels(labels, *other, *scan).cancelled);
}

}  // namespace
}  // namespace vs
