// The Maps panel under the mouse: selecting a key or point moves no control, keys and points
// keep a minimum gap when dragged onto a neighbour, values take the data's precision, and the
// bar's tooltip stays off the fields under it.
#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "core/util/image_io.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

const json kWait = {{"type", "wait"}, {"frames", 3}};

// The cursor rests on the message line, where nothing shows a tooltip.
json park(const json& layout) { return at(centre_of(layout, "message"), {{"shift", false}, {"ctrl", false}}); }

// Window x of `value` on the colour bar or the opacity plot (both inset 6 px from their rects).
float x_on(const std::array<float, 4>& r, const json& state, double value) {
    const auto range = state.at("volume").at("range").get<std::array<double, 2>>();
    const float left = r[0] + 6.0f, right = r[2] - 6.0f;
    return left + float((value - range[0]) / (range[1] - range[0])) * (right - left);
}

// Window y of opacity `alpha` on the plot (linear axis).
float y_on(const std::array<float, 4>& r, double alpha) {
    const float top = r[1] + 6.0f, bottom = r[3] - 6.0f;
    return bottom - float(alpha) * (bottom - top);
}

struct MapsRun {
    json layout;      // the state before any event
    ExplorerRun run;  // after them
};

// Opens the small phantom scene once for the layout, then again with the events `edit` adds.
MapsRun run_maps(const std::string& dir, const std::function<void(json&, const json&)>& edit) {
    write_small_scene(dir + "/small.vseeds.json");
    MapsRun m;
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    EXPECT_EQ(layout.exit_code, 0) << layout.log;
    m.layout = layout.state;
    json events = {{{"type", "wait_idle"}}};
    edit(events, m.layout);
    for (const json& e : json::array({park(m.layout), {{"type", "wait"}, {"frames", 5}}, {{"type", "wait_idle"}}}))
        events.push_back(e);
    m.run = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    EXPECT_EQ(m.run.exit_code, 0) << m.run.log;
    return m;
}

std::vector<double> values_of(const json& entries) {
    std::vector<double> v;
    for (const json& e : entries) v.push_back(e.at(0).get<double>());
    return v;
}

TEST(ExplorerMaps, SelectingAKeyOrAPointMovesNoControl) {
    const std::string dir = test_folder("maps_fixed_layout");
    const MapsRun m = run_maps(dir, [](json& events, const json& layout) {
        const auto bar = rect_of(layout, "colour_bar"), plot = rect_of(layout, "opacity_plot");
        click(events, {x_on(bar, layout, 1125.0), 0.5f * (bar[1] + bar[3])});  // a new key, selected
        events.push_back(kWait);
        click(events, {x_on(plot, layout, 700.0), y_on(plot, 0.5)});  // a new point, selected
        events.push_back(kWait);
    });
    ASSERT_FALSE(m.run.state.is_null());
    ASSERT_TRUE(m.run.state["scene"]["colour_map"].contains("keys")) << "no key was added";
    ASSERT_TRUE(m.run.state["scene"]["opacity_map"].contains("points")) << "no point was added";
    for (const char* name : {"colour_interpolation", "opacity_interpolation", "colour_key_value", "opacity_point_value"})
        EXPECT_EQ(rect_of(m.run.state, name), rect_of(m.layout, name)) << name << " moved when a key or point was selected";
}

TEST(ExplorerMaps, KeysAndPointsDraggedOntoANeighbourKeepAGapAndWholeValues) {
    const std::string dir = test_folder("maps_min_gap");
    const MapsRun m = run_maps(dir, [](json& events, const json& layout) {
        const auto bar = rect_of(layout, "colour_bar"), plot = rect_of(layout, "opacity_plot");
        const float y = 0.5f * (bar[1] + bar[3]);
        // The red key at 1250 dragged onto (and past) the skin key at 1000.
        drag(events, {x_on(bar, layout, 1250.0), y}, {x_on(bar, layout, 990.0), y});
        events.push_back(kWait);
        // The vessel point (1300, 0.4) dragged along onto the point at 1100 (opacity 0).
        drag(events, {x_on(plot, layout, 1300.0), y_on(plot, 0.4)}, {x_on(plot, layout, 1090.0), y_on(plot, 0.4)});
        events.push_back(kWait);
    });
    ASSERT_FALSE(m.run.state.is_null());
    const auto range = m.run.state["volume"]["range"].get<std::array<double, 2>>();
    const double gap = 0.002 * (range[1] - range[0]);
    for (const auto& [what, entries] : {std::pair{"colour keys", m.run.state["scene"]["colour_map"]["keys"]},
                                         std::pair{"opacity points", m.run.state["scene"]["opacity_map"]["points"]}}) {
        SCOPED_TRACE(what);
        const std::vector<double> v = values_of(entries);
        ASSERT_GE(v.size(), 3u) << "nothing was edited: " << entries;
        for (std::size_t i = 1; i < v.size(); ++i) EXPECT_GE(v[i] - v[i - 1], gap) << v[i - 1] << " and " << v[i];
        // Whole units on this data (its range spans thousands), so a value shown is the value kept.
        for (const double x : v) EXPECT_EQ(x, std::round(x));
    }
    const std::vector<double> keys = values_of(m.run.state["scene"]["colour_map"]["keys"]);
    EXPECT_EQ(std::count(keys.begin(), keys.end(), 1250.0), 0) << "the key was not dragged";
}

TEST(ExplorerMaps, NewKeysAndPointsTakeTheDatasPrecision) {
    const std::string dir = test_folder("maps_precision");
    const MapsRun m = run_maps(dir, [](json& events, const json& layout) {
        const auto bar = rect_of(layout, "colour_bar"), plot = rect_of(layout, "opacity_plot");
        click(events, {x_on(bar, layout, 1123.37) + 0.3f, 0.5f * (bar[1] + bar[3])});
        events.push_back(kWait);
        click(events, {x_on(plot, layout, 703.61) + 0.3f, y_on(plot, 0.5)});
        events.push_back(kWait);
    });
    ASSERT_FALSE(m.run.state.is_null());
    const std::vector<double> keys = values_of(m.run.state["scene"]["colour_map"]["keys"]);
    const std::vector<double> points = values_of(m.run.state["scene"]["opacity_map"]["points"]);
    ASSERT_EQ(keys.size(), 8u);
    ASSERT_EQ(points.size(), 11u);
    for (const double x : keys) EXPECT_EQ(x, std::round(x)) << "a key at " << x;
    for (const double x : points) EXPECT_EQ(x, std::round(x)) << "a point at " << x;
}

TEST(ExplorerMaps, TheBarsTooltipLeavesTheKeyFieldsInSight) {
    const std::string dir = test_folder("maps_tooltip");
    const MapsRun m = run_maps(dir, [&dir](json& events, const json& layout) {
        const auto bar = rect_of(layout, "colour_bar");
        const float y = 0.5f * (bar[1] + bar[3]);
        click(events, {x_on(bar, layout, 1125.0), y});  // select a key: its fields fill in
        for (const json& e : json::array({park(layout), kWait, {{"type", "wait_idle"}},
                                          {{"type", "screenshot"}, {"path", dir + "/resting.png"}},
                                          at({x_on(bar, layout, 600.0), y}), {{"type", "wait"}, {"frames", 5}},
                                          {{"type", "screenshot"}, {"path", dir + "/hovering.png"}}}))
            events.push_back(e);
    });
    ASSERT_FALSE(m.run.state.is_null());
    const Image resting = read_image(dir + "/resting.png"), hovering = read_image(dir + "/hovering.png");
    const std::array<float, 4> whole{0.0f, 0.0f, float(resting.width), float(resting.height)};
    EXPECT_GT(diff_in_rect(resting, hovering, whole).total, 200) << "no tooltip showed";
    for (const char* field : {"colour_key_colour", "colour_key_value"})
        EXPECT_EQ(diff_in_rect(resting, hovering, rect_of(m.run.state, field)).total, 0) << "the tooltip covers " << field;
}

}  // namespace
}  // namespace vs::testing
