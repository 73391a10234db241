// Window/level: the linear mapping, the CT presets, percentile auto-levels and the drag.
#include <gtest/gtest.h>

#include "core/maps/window_level.h"

namespace vs {
namespace {

TEST(WindowLevel, BlackBelowWhiteAboveLinearBetween) {
    const WindowLevel w{40, 80};  // brain: 0..80 HU
    EXPECT_EQ(window_grey(-10, w), 0.0);
    EXPECT_EQ(window_grey(0, w), 0.0);
    EXPECT_DOUBLE_EQ(window_grey(40, w), 0.5);
    EXPECT_DOUBLE_EQ(window_grey(60, w), 0.75);
    EXPECT_EQ(window_grey(80, w), 1.0);
    EXPECT_EQ(window_grey(1000, w), 1.0);
}

TEST(WindowLevel, TheCtPresetsAreTheUsualOnes) {
    std::map<std::string, WindowLevel> by_name;
    for (const WindowPreset& p : ct_window_presets()) by_name[p.name] = p.window;
    EXPECT_EQ(by_name.at("brain"), (WindowLevel{40, 80}));
    EXPECT_EQ(by_name.at("soft tissue"), (WindowLevel{50, 350}));
    EXPECT_EQ(by_name.at("bone"), (WindowLevel{400, 1800}));
    EXPECT_EQ(by_name.at("lung"), (WindowLevel{-600, 1500}));
}

VolumePtr ramp_volume(ScalarType type, const std::string& modality, float offset) {
    // 100 x 10 x 10: value i + offset in column i, so the percentiles are known exactly.
    std::vector<float> v(10000);
    for (int k = 0; k < 10; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 100; ++i) v[(k * 10 + j) * 100 + i] = float(i) + offset;
    auto vol = std::make_shared<Volume>(100, 10, 10, glm::dvec3(1.0), std::move(v), type, "ramp");
    vol->set_modality(modality);
    return vol;
}

TEST(WindowLevel, PercentileWindowSpansThe1stTo99thPercentile) {
    const VolumePtr v = ramp_volume(ScalarType::u8, "", 0.0f);
    const WindowLevel w = percentile_window(*v);
    // 1 % of the voxels lie below value 1 (column 0), 99 % below 99; bins 4096 over 0..99.
    EXPECT_NEAR(w.level - 0.5 * w.width, 0.0, 0.05);
    EXPECT_NEAR(w.level + 0.5 * w.width, 98.0, 0.05);
    EXPECT_EQ(default_window(*v), w);
}

TEST(WindowLevel, CalibratedCtOpensOnTheSoftTissueWindow) {
    const VolumePtr v = ramp_volume(ScalarType::i16, "CT", -1000.0f);
    EXPECT_EQ(default_window(*v), (WindowLevel{50, 350}));
}

TEST(WindowLevel, DragRightWidensDownRaisesTheLevel) {
    const ValueRange r{0.0f, 1000.0f};
    const WindowLevel w = drag_window({500, 200}, 50, -25, 500, r);  // 2 units per pixel
    EXPECT_DOUBLE_EQ(w.width, 300.0);
    EXPECT_DOUBLE_EQ(w.level, 450.0);
    EXPECT_GT(drag_window({500, 200}, -1000, 0, 500, r).width, 0.0);
}

}  // namespace
}  // namespace vs
