// The map makers' editing logic, driven without ImGui: axes, hit-testing, insert, move, delete.
#include <gtest/gtest.h>

#include "core/maps/map_edit.h"
#include "core/maps/transfer_function.h"

namespace vs {
namespace {

const PlotFrame kFrame{{0, 100}, 10, 210, 0, 100, false};  // 2 pixels per data unit

TEST(MapEdit, PlotFrameMapsBothWays) {
    EXPECT_EQ(kFrame.x_of(0), 10.0);
    EXPECT_EQ(kFrame.x_of(50), 110.0);
    EXPECT_EQ(kFrame.value_of(110), 50.0);
    EXPECT_EQ(kFrame.value_of(-1000), 0.0);  // clamped into the range
    EXPECT_EQ(kFrame.value_of(1000), 100.0);
    EXPECT_EQ(kFrame.y_of(0), 100.0);
    EXPECT_EQ(kFrame.y_of(1), 0.0);
    EXPECT_EQ(kFrame.alpha_of(25), 0.75);
    EXPECT_EQ(kFrame.alpha_of(500), 0.0);
}

TEST(MapEdit, LogOpacityAxisKeepsEndsAndSpreadsSmallOpacities) {
    EXPECT_EQ(opacity_to_axis(0, true), 0.0);
    EXPECT_DOUBLE_EQ(opacity_to_axis(1, true), 1.0);
    // A thousandth of opacity gets a tenth of the height (a linear axis gives it 1/1000).
    EXPECT_NEAR(opacity_to_axis(0.001, true), 0.1, 0.001);
    for (double a : {0.0, 1e-4, 0.003, 0.05, 0.5, 0.99, 1.0}) {
        EXPECT_NEAR(axis_to_opacity(opacity_to_axis(a, true), true), a, 1e-12) << a;
        EXPECT_EQ(axis_to_opacity(opacity_to_axis(a, false), false), a);
    }
    for (double f = 0.0; f < 1.0; f += 0.01)
        EXPECT_LT(axis_to_opacity(f, true), axis_to_opacity(f + 0.01, true)) << "monotone at " << f;
    PlotFrame log = kFrame;
    log.log_opacity = true;
    EXPECT_NEAR(log.alpha_of(log.y_of(0.002)), 0.002, 1e-12);
}

TEST(MapEdit, HitTestingPicksTheNearestMarkerWithinTolerance) {
    const std::vector<ColourKey> keys = {{0, {}}, {10, {}}, {13, {}}};  // x = 10, 30, 36
    EXPECT_EQ(hit_key(keys, kFrame, 12, 5), 0u);
    EXPECT_EQ(hit_key(keys, kFrame, 34, 5), 2u);  // nearer to 36 than to 30
    EXPECT_EQ(hit_key(keys, kFrame, 32, 5), 1u);
    EXPECT_FALSE(hit_key(keys, kFrame, 60, 5));
    const std::vector<OpacityPoint> points = {{0, 0}, {50, 0.5}};  // (10, 100), (110, 50)
    EXPECT_EQ(hit_point(points, kFrame, 113, 46, 6), 1u);
    EXPECT_FALSE(hit_point(points, kFrame, 110, 40, 6));  // right value, wrong opacity
}

TEST(MapEdit, InsertKeepsOrderAndDistinctValues) {
    std::vector<OpacityPoint> p = {{0, 0}, {50, 1}, {100, 0}};
    EXPECT_EQ(insert_sorted(p, OpacityPoint{75, 0.5}), 2u);
    EXPECT_EQ(insert_sorted(p, OpacityPoint{-5, 0.1}), 0u);
    EXPECT_EQ(insert_sorted(p, OpacityPoint{50, 0.2}), 3u);  // at an existing value: just above it
    for (std::size_t i = 1; i < p.size(); ++i) EXPECT_LT(p[i - 1].value, p[i].value);
    // Nothing is lost when the map is evaluated: equal values would have merged.
    EXPECT_EQ(OpacityFunction({p, OpacityInterpolation::linear}, {0, 100}).points().size(), p.size());
}

TEST(MapEdit, MovingKeepsOrderAndStaysInRange) {
    std::vector<ColourKey> k = {{0, {}}, {40, {}}, {60, {}}, {100, {}}};
    move_to(k, 1, 90, {0, 100});  // cannot pass its neighbour at 60
    EXPECT_LT(k[1].value, 60.0);
    EXPECT_GT(k[1].value, 59.999);
    move_to(k, 1, 20, {0, 100});
    EXPECT_EQ(k[1].value, 20.0);
    move_to(k, 3, 500, {0, 100});  // the last key stops at the range's end
    EXPECT_EQ(k[3].value, 100.0);
    move_to(k, 0, -7, {0, 100});
    EXPECT_EQ(k[0].value, 0.0);
    for (std::size_t i = 1; i < k.size(); ++i) EXPECT_LT(k[i - 1].value, k[i].value);
    // A neighbour outside the range still bounds the move.
    std::vector<ColourKey> wide = {{-1e9, {}}, {5, {}}, {1e9, {}}};
    move_to(wide, 0, 50, {0, 10});
    EXPECT_LT(wide[0].value, 5.0);
}

// The map makers keep a minimum gap (a fraction of the value range): a key dragged onto its
// neighbour stops that far from it rather than a double's step away, where both look like one.
TEST(MapEdit, MovingKeepsTheMinimumGapFromTheNeighbours) {
    std::vector<ColourKey> k = {{1000, {}}, {1400, {}}, {2000, {}}};
    move_to(k, 0, 1400, {0, 2400}, 5.0);
    EXPECT_EQ(k[0].value, 1395.0);
    move_to(k, 2, 0, {0, 2400}, 5.0);
    EXPECT_EQ(k[2].value, 1405.0);
    std::vector<ColourKey> tight = {{0, {}}, {3, {}}, {8, {}}};
    move_to(tight, 1, 7, {0, 2400}, 5.0);  // no room for two gaps: half way between them
    EXPECT_EQ(tight[1].value, 4.0);
    // Without a gap the old bound holds: just short of the neighbour.
    std::vector<OpacityPoint> p = {{0, 0}, {50, 1}};
    move_to(p, 0, 60, {0, 100});
    EXPECT_LT(p[0].value, 50.0);
    EXPECT_GT(p[0].value, 49.999);
}

TEST(MapEdit, DeletingNeverEmptiesTheMap) {
    std::vector<OpacityPoint> p = {{0, 0}, {1, 1}};
    EXPECT_TRUE(erase_keeping_one(p, 0));
    EXPECT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].value, 1.0);
    EXPECT_FALSE(erase_keeping_one(p, 0));
    EXPECT_FALSE(erase_keeping_one(p, 5));
    EXPECT_EQ(p.size(), 1u);
}

TEST(MapEdit, RescaleStretchesKeysOntoTheRange) {
    const auto k = rescale_keys({{0, {1, 0, 0}}, {0.25, {0, 1, 0}}, {1, {0, 0, 1}}}, {1000, 3000});
    EXPECT_EQ(k[0].value, 1000.0);
    EXPECT_EQ(k[1].value, 1500.0);
    EXPECT_EQ(k[2].value, 3000.0);
    EXPECT_EQ(k[1].rgb, glm::dvec3(0, 1, 0));
}

}  // namespace
}  // namespace vs
