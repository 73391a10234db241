// The map makers' precision: whole units for integer data and wide ranges, a few significant
// digits of the range otherwise, and a minimum gap of whole steps.
#include <gtest/gtest.h>

#include "ui/session/value_format.h"

namespace vs::ui {
namespace {

TEST(ValueFormat, IntegerDataShowsWholeUnits) {
    const ValueFormat f = value_format({0.0f, 255.0f}, true);
    EXPECT_EQ(f.decimals, 0);
    EXPECT_EQ(f.text(1400.0000000000002), "1400");
    EXPECT_EQ(f.round(12.6), 13.0);
    EXPECT_EQ(f.min_gap, 1.0);  // 0.2% of 255 rounds up to one step
}

TEST(ValueFormat, FractionalDataShowsFourSignificantDigitsOfTheRange) {
    const ValueFormat unit = value_format({0.0f, 1.0f}, false);
    EXPECT_EQ(unit.decimals, 3);
    EXPECT_EQ(unit.text(0.123456), "0.123");
    EXPECT_DOUBLE_EQ(unit.min_gap, 0.002);
    const ValueFormat hu = value_format({-1024.0f, 3071.0f}, false);
    EXPECT_EQ(hu.decimals, 0);
    EXPECT_DOUBLE_EQ(hu.min_gap, 9.0);  // 0.2% of 4095, rounded up to whole units
    const ValueFormat flat = value_format({5.0f, 5.0f}, false);  // no span: still a usable format
    EXPECT_EQ(flat.decimals, 3);
    EXPECT_GT(flat.min_gap, 0.0);
}

TEST(ValueFormat, IntegerSourcesAreIntegerValuedUnlessARescaleMadeThemFractional) {
    const Volume counts(2, 1, 1, glm::dvec3(1.0), std::vector<float>{0.0f, 2400.0f}, ScalarType::u16, "u16");
    EXPECT_TRUE(integer_valued(counts));
    const Volume rescaled(2, 1, 1, glm::dvec3(1.0), std::vector<float>{0.0f, 0.5f}, ScalarType::u16, "slope 0.5");
    EXPECT_FALSE(integer_valued(rescaled));
    const Volume floats(2, 1, 1, glm::dvec3(1.0), std::vector<float>{0.0f, 0.5f}, ScalarType::f32, "f");
    EXPECT_FALSE(integer_valued(floats));
}

}  // namespace
}  // namespace vs::ui
