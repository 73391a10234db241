// The explorer's standard views, reset view, slicer orientation and window/level drag, end to
// end under Xvfb through replayed clicks, keys and drags.
#include <cmath>
#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/io/phantoms.h"
#include "core/util/image_io.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

json move_to(float x, float y) { return {{"type", "move"}, {"x", x}, {"y", y}}; }
json click_on(const json& state, const std::string& rect) {
    const auto c = centre_of(state, rect);
    return json::array({move_to(c[0], c[1]), {{"type", "down"}, {"button", 0}}, {{"type", "up"}, {"button", 0}}});
}
void append(json& events, const json& more) {
    for (const json& e : more) events.push_back(e);
}
const json kPark = {{"type", "move"}, {"x", 20}, {"y", 700}, {"shift", false}, {"ctrl", false}};

glm::dvec3 vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

TEST(ExplorerViews, ViewButtonsKeysAndResetViewToTheOpenedCamera) {
    const std::string dir = test_folder("views");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const glm::dvec3 opened = vec(layout.state["scene"]["camera"]["eye_dir"]);

    json events = {{{"type", "wait_idle"}}};
    append(events, click_on(layout.state, "view S"));
    append(events, {kPark, {{"type", "wait_idle"}}, {{"type", "state"}, {"path", dir + "/superior.json"}},
                    {{"type", "screenshot"}, {"path", dir + "/superior.png"}}});
    append(events, {{{"type", "key"}, {"key", "L"}, {"shift", true}}, {{"type", "wait_idle"}},
                    {{"type", "state"}, {"path", dir + "/left.json"}}});
    append(events, {{{"type", "key"}, {"key", "R"}}, {{"type", "wait_idle"}},
                    {{"type", "screenshot"}, {"path", dir + "/reset.png"}}});
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;

    const json superior = json::parse(std::ifstream(dir + "/superior.json"));
    EXPECT_EQ(vec(superior["scene"]["camera"]["eye_dir"]), glm::dvec3(0, 0, 1));
    EXPECT_EQ(vec(superior["scene"]["camera"]["up"]), glm::dvec3(0, -1, 0)) << "S is shown with anterior up";
    const json left = json::parse(std::ifstream(dir + "/left.json"));
    EXPECT_EQ(vec(left["scene"]["camera"]["eye_dir"]), glm::dvec3(1, 0, 0));
    EXPECT_NEAR(glm::length(vec(r.state["scene"]["camera"]["eye_dir"]) - opened), 0.0, 1e-9)
        << "R returns to the scene file's camera";
    const auto rect = r.state.at("rects").at("render").get<std::array<float, 4>>();
    const RegionDiff d = diff_in_rect(read_image(dir + "/superior.png"), read_image(dir + "/reset.png"), rect);
    EXPECT_GT(d.total, int(0.03 * (rect[2] - rect[0]) * (rect[3] - rect[1])));
}

TEST(ExplorerViews, TheSlicerStartsAxialAndARightDragSetsTheWindow) {
    const std::string dir = test_folder("window_level");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    EXPECT_EQ(vec(layout.state["slice"]["normal"]), glm::dvec3(0, 0, 1)) << "axial first";
    EXPECT_EQ(layout.state["slice"]["colour_map"], false) << "greyscale first";
    const double level0 = layout.state["slice"]["window"][0], width0 = layout.state["slice"]["window"][1];

    const auto c = centre_of(layout.state, "slicer");
    const auto slicer = layout.state.at("rects").at("slicer").get<std::array<float, 4>>();
    json events = {{{"type", "wait_idle"}}, {{"type", "screenshot"}, {"path", dir + "/before.png"}}, move_to(c[0], c[1]),
                   {{"type", "down"}, {"button", 1}}};
    for (int i = 1; i <= 4; ++i) events.push_back(move_to(c[0] + 10.0f * i, c[1] + 5.0f * i));
    append(events, {{{"type", "up"}, {"button", 1}}, kPark, {{"type", "wait_idle"}},
                    {{"type", "screenshot"}, {"path", dir + "/after.png"}}});
    append(events, click_on(layout.state, "slicer Coronal"));
    append(events, {kPark, {{"type", "wait_idle"}}});
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;

    // drag_window: a view height of drag changes width or level by the value span.
    const ValueRange range = make_head_phantom({96, 96, 48})->range();
    const double per_pixel = range.span() / double(slicer[3] - slicer[1]);
    EXPECT_NEAR(r.state["slice"]["window"][1].get<double>() - width0, 40.0 * per_pixel, 1e-3 * per_pixel);
    EXPECT_NEAR(r.state["slice"]["window"][0].get<double>() - level0, 20.0 * per_pixel, 1e-3 * per_pixel);
    EXPECT_EQ(vec(r.state["slice"]["normal"]), glm::dvec3(0, 1, 0)) << "coronal looks toward posterior";
    const RegionDiff d = diff_in_rect(read_image(dir + "/before.png"), read_image(dir + "/after.png"), slicer);
    EXPECT_GT(d.total, int(0.05 * (slicer[2] - slicer[0]) * (slicer[3] - slicer[1]))) << "the slice re-greyed";
    EXPECT_TRUE(r.state["seeds"].size() == 1) << "a right-drag plants no seed";
}

// A volume whose file states no orientation and stores its slices from the top down: the
// information pane's "Flip S-I" reads it again as LPI, which turns it upright (superior up in the
// anterior view), keeps its maps, and tells the user what it did.
TEST(ExplorerViews, FlipSIInTheInformationPaneTurnsAnUnorientedVolumeUpright) {
    const std::string dir = test_folder("flip_si");
    const std::string path = write_unoriented_nrrd(dir);
    // The information pane sits at the foot of the controls: scroll there first.
    const json scroll = json::array({move_to(60, 300), {{"type", "wheel"}, {"dy", -30}}, {{"type", "wait"}, {"frames", 3}},
                                     {{"type", "wheel"}, {"dy", -30}}, {{"type", "wait"}, {"frames", 3}}});
    json find = {{{"type", "wait_idle"}}};
    append(find, scroll);
    const ExplorerRun layout = run_explorer(dir, {path}, find);
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    ASSERT_TRUE(layout.state["rects"].contains("flip_si")) << layout.state["rects"];
    EXPECT_EQ(layout.state["scene"]["volume"]["orientation"], "");
    const json maps = layout.state["scene"]["opacity_map"];

    json events = {{{"type", "wait_idle"}}};
    append(events, scroll);
    append(events, click_on(layout.state, "flip_si"));
    append(events, {kPark, {{"type", "wait"}, {"frames", 10}}, {{"type", "wait_idle"}}});
    const ExplorerRun r = run_explorer(dir, {path}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["scene"]["volume"]["orientation"], "LPI") << r.state["message"];
    const std::string message = r.state["message"]["text"].get<std::string>();
    EXPECT_NE(message.find("Showing orientation LPI"), std::string::npos) << message;
    EXPECT_NE(message.find("overrides the stored LPS"), std::string::npos) << message;
    EXPECT_EQ(vec(r.state["scene"]["camera"]["up"]), glm::dvec3(0, 0, 1));
    EXPECT_EQ(vec(r.state["scene"]["camera"]["eye_dir"]), glm::dvec3(0, -1, 0));
    EXPECT_EQ(r.state["scene"]["opacity_map"], maps) << "the maps must stay";
    EXPECT_EQ(r.state["render"]["error"], "");
}

}  // namespace
}  // namespace vs::testing
