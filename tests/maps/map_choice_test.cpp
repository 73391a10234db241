// The maps a volume opens with: Hounsfield, stored-CT and relative data told apart by modality
// and histogram (synthetic volumes whose histograms are known by construction).
#include <gtest/gtest.h>

#include <variant>

#include "core/maps/map_choice.h"
#include "core/maps/transfer_function.h"
#include "core/volume/value_stats.h"

namespace vs {
namespace {

// A 20^3 volume holding `a` in the first `fa` of the voxels, `b` in the next `fb`, `c` in the rest.
VolumePtr three_classes(float a, double fa, float b, double fb, float c, ScalarType type,
                        const std::string& modality = "") {
    const int n = 20, count = n * n * n;
    std::vector<float> v(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) v[i] = i < fa * count ? a : i < (fa + fb) * count ? b : c;
    auto vol = std::make_shared<Volume>(n, n, n, glm::dvec3(1.0), std::move(v), type, "classes");
    vol->set_modality(modality);
    return vol;
}

std::string colour_preset(const MapChoice& c) {
    const auto* p = std::get_if<ColourPresetSource>(&c.colour.source);
    return p ? p->name : "";
}

TEST(MapChoice, HounsfieldCtWithModalityGetsTheHuPresets) {
    // Air, soft tissue, bone in HU.
    const VolumePtr v = three_classes(-1000, 0.5, 40, 0.4, 1200, ScalarType::i16, "CT");
    EXPECT_EQ(value_units(*v), ValueUnits::hounsfield);
    EXPECT_EQ(colour_preset(choose_maps(*v)), "ct-hu-skin-bone");
}

TEST(MapChoice, HounsfieldHistogramWithoutModalityIsRecognised) {
    // Padding at -2048 outside the scanner's field of view, air, tissue, bone.
    const VolumePtr v = three_classes(-2048, 0.2, -1000, 0.3, 300, ScalarType::i16);
    EXPECT_EQ(value_units(*v), ValueUnits::hounsfield);
}

TEST(MapChoice, CtStoredFromZeroLikeCtheadGetsTheCtheadUnitPresets) {
    // CThead: air near 0, soft tissue about 1050, bone to 3272.
    const VolumePtr v = three_classes(0, 0.55, 1050, 0.4, 3272, ScalarType::u16);
    EXPECT_EQ(value_units(*v), ValueUnits::ct_stored);
    const MapChoice c = choose_maps(*v);
    EXPECT_EQ(colour_preset(c), "ct-skin-bone");
    // The bone opacity is where the CThead presets put it (not stretched over the range).
    EXPECT_GT(OpacityFunction(c.opacity, v->range())(2600.0), 0.5);
    EXPECT_EQ(OpacityFunction(c.opacity, v->range())(100.0), 0.0);
}

TEST(MapChoice, AnMriIsRelativeAndItsBackgroundIsTransparent) {
    // Background 0..5 (half the voxels), tissue at 80, bright fat at 200: no HU air peak.
    const VolumePtr v = three_classes(3, 0.5, 80, 0.45, 200, ScalarType::u8);
    EXPECT_EQ(value_units(*v), ValueUnits::relative);
    const MapChoice c = choose_maps(*v);
    EXPECT_EQ(colour_preset(c), "mri-warm");
    const OpacityFunction a(c.opacity, v->range());
    EXPECT_EQ(a(3.0), 0.0) << "the background must not fog the view";
    EXPECT_GT(a(80.0), 0.3) << "tissue must show";
}

TEST(MapChoice, TheModalityOverridesTheHistogram) {
    // An MR series whose numbers happen to look like stored CT stays relative.
    EXPECT_EQ(value_units(*three_classes(0, 0.55, 1050, 0.4, 3272, ScalarType::u16, "MR")), ValueUnits::relative);
    // CT without rescale (no negative values) is stored CT, whatever the histogram.
    EXPECT_EQ(value_units(*three_classes(0, 0.1, 500, 0.1, 900, ScalarType::u16, "CT")), ValueUnits::ct_stored);
}

TEST(MapChoice, HounsfieldOffsetsPerUnits) {
    EXPECT_EQ(hounsfield_offset(ValueUnits::hounsfield), 0.0);
    EXPECT_EQ(hounsfield_offset(ValueUnits::ct_stored), 1024.0);
    EXPECT_FALSE(hounsfield_offset(ValueUnits::relative).has_value());
}

TEST(MapChoice, ConstantDataStillGetsValidMaps) {
    const VolumePtr v = three_classes(7, 1.0, 7, 0.0, 7, ScalarType::u8);
    const MapChoice c = choose_maps(*v);
    EXPECT_NO_THROW(OpacityFunction(c.opacity, v->range()));
}

TEST(ValueStats, PercentilesAndOtsuOnAKnownHistogram) {
    const ValueRange r{0.0f, 100.0f};
    std::vector<std::uint64_t> bins(100, 0);
    bins[10] = 600;  // value 10
    bins[70] = 400;  // value 70
    EXPECT_DOUBLE_EQ(histogram_percentile(bins, 0.5, r), 10.0);
    EXPECT_DOUBLE_EQ(histogram_percentile(bins, 0.7, r), 70.0);
    EXPECT_DOUBLE_EQ(histogram_fraction(bins, r, 60.0, 80.0), 0.4);
    const double t = otsu_threshold(bins, r);
    EXPECT_GT(t, 10.0);
    EXPECT_LE(t, 70.0);
}

}  // namespace
}  // namespace vs
