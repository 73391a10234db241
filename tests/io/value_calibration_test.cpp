// What a file states its values measure, carried from the loaders into map choice: a DICOM CT
// series with a rescale is in HU whatever its range (soft-tissue, bone-only and air-free crops,
// slopes 0.5..2, intercepts -1000..-3024, signed and unsigned pixels); a CT without rescale is
// guessed; an MR rescale is not HU; NIfTI and NRRD headers that name their units are believed.
#include <gtest/gtest.h>
#include <nifti2_io.h>

#include <cmath>
#include <cstring>
#include <ostream>

#include "core/io/load_volume.h"
#include "core/io/value_statements.h"
#include "core/maps/map_choice.h"
#include "core/maps/window_level.h"
#include "dicom_slice_writer.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

constexpr int kN = 8, kSlices = 3;

// Values spread evenly over [lo, hi] (a crop's range), in no particular spatial order.
double spread(int i, int j, int k, double lo, double hi) { return lo + (hi - lo) * double((i * 7 + j * 13 + k * 29) % 64) / 63.0; }

struct Series {
    double lo = 0, hi = 2000;  // HU the crop holds
    test::SliceSpec spec;
};

// A series whose stored values are (HU - intercept) / slope, as a scanner writes them.
VolumePtr load_series(const test::TempDir& dir, Series s) {
    s.spec.columns = s.spec.rows = kN;
    s.spec.series_uid = test::new_series_uid();
    for (int k = 0; k < kSlices; ++k) {
        std::vector<double> stored;
        for (int j = 0; j < kN; ++j)
            for (int i = 0; i < kN; ++i) stored.push_back((spread(i, j, k, s.lo, s.hi) - s.spec.intercept) / s.spec.slope);
        s.spec.position = {0.0, 0.0, double(k)};
        test::write_slice(dir.file("IM" + std::to_string(k + 1) + ".dcm"), s.spec, stored);
    }
    return load_volume(dir.path().string());
}

const char* colour_preset(const MapChoice& c) {
    const auto* p = std::get_if<ColourPresetSource>(&c.colour.source);
    return p ? p->name.c_str() : "(not a preset)";
}

struct Calibrated {
    double slope, intercept, lo, hi;
    bool unsigned_pixels;
};

void PrintTo(const Calibrated& c, std::ostream* out) {
    *out << "slope " << c.slope << ", intercept " << c.intercept << ", " << c.lo << ".." << c.hi << " HU, "
         << (c.unsigned_pixels ? "uint16" : "int16");
}

class CalibratedCt : public ::testing::TestWithParam<Calibrated> {};

TEST_P(CalibratedCt, IsInHounsfieldUnitsWhateverItsRange) {
    const Calibrated c = GetParam();
    test::TempDir dir;
    Series s{c.lo, c.hi, {}};
    s.spec.slope = c.slope;
    s.spec.intercept = c.intercept;
    s.spec.unsigned_pixels = c.unsigned_pixels;
    const VolumePtr v = load_series(dir, s);
    ASSERT_NEAR(v->range().min, c.lo, 1.0);
    ASSERT_NEAR(v->range().max, c.hi, 1.0);
    EXPECT_EQ(v->value_calibration().units, StatedUnits::hounsfield);
    const UnitsDecision d = decide_value_units(*v);
    EXPECT_EQ(d.units, ValueUnits::hounsfield);
    EXPECT_EQ(d.basis, UnitsBasis::stated);
    EXPECT_NE(d.why.find("stated by the file"), std::string::npos) << d.why;
    EXPECT_NE(d.why.find("Modality CT"), std::string::npos) << d.why;
    EXPECT_STREQ(colour_preset(choose_maps(*v)), "ct-hu-skin-bone");
    // The soft-tissue window in HU, not one moved by 1024 or placed by percentiles.
    EXPECT_EQ(default_window(*v).level, ct_window_presets()[1].window.level);
    EXPECT_EQ(default_window(*v).width, ct_window_presets()[1].window.width);
}

INSTANTIATE_TEST_SUITE_P(Crops, CalibratedCt,
                         ::testing::Values(Calibrated{1, -1024, 0, 2000, false},   // no air: the reported case
                                           Calibrated{1, -1024, 0, 2000, true},
                                           Calibrated{0.5, -1024, 20, 80, true},   // soft tissue only
                                           Calibrated{2, -1000, 300, 1500, false},  // bone only
                                           Calibrated{1, -3024, -1000, 2000, true},  // with air
                                           Calibrated{1, 0, 100, 3000, false}));    // the identity rescale, stated

TEST(DicomCalibration, StatementNamesTheRescaleAndModality) {
    test::TempDir dir;
    Series s;
    s.spec.intercept = -1024;
    const VolumePtr v = load_series(dir, s);
    EXPECT_EQ(v->value_calibration().statement, "DICOM RescaleIntercept -1024, RescaleSlope 1, Modality CT");
}

TEST(DicomCalibration, CtWithoutRescaleIsGuessedFromItsRange) {
    test::TempDir dir;
    Series s{0, 4095, {}};
    s.spec.rescale_tags = false;
    s.spec.unsigned_pixels = true;
    const VolumePtr v = load_series(dir, s);
    EXPECT_EQ(v->value_calibration().units, StatedUnits::not_stated);
    const UnitsDecision d = decide_value_units(*v);
    EXPECT_EQ(d.basis, UnitsBasis::guessed);
    EXPECT_EQ(d.units, ValueUnits::ct_stored);
    EXPECT_NE(d.why.find("guessed"), std::string::npos) << d.why;
}

TEST(DicomCalibration, MrRescaleIsNotHounsfield) {
    test::TempDir dir;
    Series s{-1000, 1000, {}};  // a range a HU guess would take for CT
    s.spec.modality = "MR";
    s.spec.slope = 2;
    s.spec.intercept = -1024;
    const VolumePtr v = load_series(dir, s);
    EXPECT_EQ(v->value_calibration().units, StatedUnits::other);
    const UnitsDecision d = decide_value_units(*v);
    EXPECT_EQ(d.units, ValueUnits::relative);
    EXPECT_EQ(d.basis, UnitsBasis::stated);
    EXPECT_STREQ(colour_preset(choose_maps(*v)), "mri-warm");
}

TEST(DicomCalibration, RescaleTypeHuStatesHounsfieldForAnyModality) {
    test::TempDir dir;
    Series s{0, 1500, {}};
    s.spec.modality = "OT";
    s.spec.intercept = -1024;
    s.spec.rescale_type = "HU";
    const VolumePtr v = load_series(dir, s);
    EXPECT_EQ(v->value_calibration().units, StatedUnits::hounsfield);
    EXPECT_EQ(value_units(*v), ValueUnits::hounsfield);
}

TEST(DicomCalibration, TheUsersSettingOverridesTheFile) {
    test::TempDir dir;
    Series s;
    s.spec.intercept = -1024;
    const VolumePtr v = load_series(dir, s);
    const UnitsDecision d = decide_value_units(*v, UnitsSetting::ct_stored);
    EXPECT_EQ(d.units, ValueUnits::ct_stored);
    EXPECT_EQ(d.basis, UnitsBasis::corrected);
    EXPECT_STREQ(colour_preset(choose_maps(*v, UnitsSetting::ct_stored)), "ct-skin-bone");
    EXPECT_STREQ(colour_preset(choose_maps(*v, UnitsSetting::relative)), "mri-warm");
}

TEST(DicomCalibration, TheTagsDecideAsTheStandardSays) {
    using io::dicom_calibration;
    EXPECT_EQ(dicom_calibration({true, 1, -1024, "US", "CT"}).units, StatedUnits::hounsfield) << "US: unspecified";
    EXPECT_EQ(dicom_calibration({true, 1, 0, "hu ", ""}).units, StatedUnits::hounsfield);
    EXPECT_EQ(dicom_calibration({true, 1, 0, "OD", "CT"}).units, StatedUnits::other) << "optical density";
    EXPECT_EQ(dicom_calibration({true, 0.01, 0, "", "PT"}).units, StatedUnits::other);
    EXPECT_EQ(dicom_calibration({true, 2, -1024, "", ""}).units, StatedUnits::rescaled);
    EXPECT_EQ(dicom_calibration({false, 1, 0, "", "CT"}).units, StatedUnits::not_stated);
    EXPECT_EQ(dicom_calibration({false, 1, 0, "", "CT"}).statement, "");
}

// An int16 NIfTI of `values` with the given header fields.
void write_nifti(const std::string& path, const std::vector<double>& values, double slope, double intercept,
                 const char* intent_name, int intent_code) {
    const int64_t dims[8] = {3, kN, kN, kSlices, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, DT_INT16, 1);
    ASSERT_NE(nim, nullptr);
    ASSERT_EQ(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
    const auto samples = test::encode_samples(values, ScalarType::i16, std::endian::native == std::endian::big);
    std::memcpy(nim->data, samples.data(), samples.size());
    nim->scl_slope = slope;
    nim->scl_inter = intercept;
    std::strncpy(nim->intent_name, intent_name, sizeof nim->intent_name - 1);
    nim->intent_code = intent_code;
    nifti_image_write(nim);
    nifti_image_free(nim);
}

std::vector<double> spread_values(double lo, double hi) {
    std::vector<double> v;
    for (int k = 0; k < kSlices; ++k)
        for (int j = 0; j < kN; ++j)
            for (int i = 0; i < kN; ++i) v.push_back(std::round(spread(i, j, k, lo, hi)));
    return v;
}

TEST(NiftiCalibration, IntentNameHuStatesHounsfield) {
    test::TempDir dir;
    write_nifti(dir.file("ct.nii"), spread_values(1024, 3024), 1, -1024, "HU", 0);
    const VolumePtr v = load_volume(dir.file("ct.nii"));
    EXPECT_EQ(v->value_calibration().units, StatedUnits::hounsfield);
    EXPECT_NE(v->value_calibration().statement.find("intent_name \"HU\""), std::string::npos);
    EXPECT_EQ(decide_value_units(*v).basis, UnitsBasis::stated);
    EXPECT_EQ(value_units(*v), ValueUnits::hounsfield);
}

TEST(NiftiCalibration, AnIntentThatIsNotHuIsNotHounsfield) {
    test::TempDir dir;
    write_nifti(dir.file("t.nii"), spread_values(-1000, 2000), 0, 0, "", NIFTI_INTENT_TTEST);
    const VolumePtr v = load_volume(dir.file("t.nii"));
    EXPECT_EQ(v->value_calibration().units, StatedUnits::other);
    EXPECT_EQ(value_units(*v), ValueUnits::relative);
}

TEST(NiftiCalibration, ARescaleAloneNamesNoUnitAndNothingIsNotStated) {
    test::TempDir dir;
    write_nifti(dir.file("scaled.nii"), spread_values(0, 100), 2, -1024, "", 0);
    EXPECT_EQ(load_volume(dir.file("scaled.nii"))->value_calibration().units, StatedUnits::rescaled);
    write_nifti(dir.file("plain.nii"), spread_values(0, 100), 0, 0, "", 0);
    const VolumePtr plain = load_volume(dir.file("plain.nii"));
    EXPECT_EQ(plain->value_calibration().units, StatedUnits::not_stated);
    EXPECT_EQ(decide_value_units(*plain).basis, UnitsBasis::guessed);
}

// An attached raw uint16 NRRD of values 0..2000 with `fields` added to its header.
VolumePtr load_nrrd(const test::TempDir& dir, const std::string& fields) {
    const auto bytes = test::encode_samples(spread_values(0, 2000), ScalarType::u16, false);
    const std::string header = "NRRD0005\ntype: uint16\ndimension: 3\nsizes: 8 8 3\nendian: little\nencoding: raw\n" +
                               fields + "\n";
    std::vector<unsigned char> file(header.begin(), header.end());
    file.insert(file.end(), bytes.begin(), bytes.end());
    test::write_file(dir.file("v.nrrd"), file);
    return load_volume(dir.file("v.nrrd"));
}

TEST(NrrdCalibration, SampleUnitsHuStatesHounsfield) {
    test::TempDir dir;
    const VolumePtr v = load_nrrd(dir, "sample units: HU\n");
    EXPECT_EQ(v->value_calibration().units, StatedUnits::hounsfield);
    EXPECT_EQ(v->value_calibration().statement, "NRRD sample units: HU");
    EXPECT_EQ(value_units(*v), ValueUnits::hounsfield);
    EXPECT_STREQ(colour_preset(choose_maps(*v)), "ct-hu-skin-bone");
}

TEST(NrrdCalibration, AUnitsKeyIsBelievedToo) {
    test::TempDir dir;
    EXPECT_EQ(load_nrrd(dir, "units:=Hounsfield\n")->value_calibration().units, StatedUnits::hounsfield);
    const VolumePtr other = load_nrrd(dir, "sample units: mm^2/s\n");
    EXPECT_EQ(other->value_calibration().units, StatedUnits::other);
    EXPECT_EQ(value_units(*other), ValueUnits::relative);
    EXPECT_EQ(load_nrrd(dir, "")->value_calibration().units, StatedUnits::not_stated);
}

}  // namespace
}  // namespace vs
