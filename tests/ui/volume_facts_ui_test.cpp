// What the explorer tells a new user about the values and the orientation of the file just
// opened, under Xvfb: a calibrated CT series is called HU with the file's statement in the
// information pane, and its correction re-chooses the maps and windows, undoably; a file that
// states no orientation says so in the message line, which offers the flips, and the View
// menu's flip turns it and is undone by Ctrl+Z.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/util/image_io.h"

#include "dicom_fixture.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;
using namespace replay;

std::string colour_preset(const json& state) { return state["scene"]["colour_map"].value("preset", std::string("?")); }

// A CT series with RescaleIntercept -1024 whose crop holds no air (0..2000 HU) is in HU: the
// pane says the file stated it, the maps and the slicer window are the HU ones; "CT numbers
// offset by 1024" re-chooses both, and Ctrl+Z brings the HU ones back.
TEST(ExplorerCalibration, ACalibratedCtIsInHuAndTheCorrectionReChoosesTheMapsUndoably) {
    const std::string dir = test_folder("calibrated_ct");
    write_calibrated_ct_series(dir + "/series");
    json find = {{{"type", "wait_idle"}}};
    scroll_controls_down(find);
    const ExplorerRun layout = run_explorer(dir, {dir + "/series", "--screenshot", dir + "/opened.png"}, find);
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const std::string why = layout.state["volume"]["units"]["why"].get<std::string>();
    EXPECT_NE(why.find("Hounsfield units, stated by the file"), std::string::npos) << why;
    EXPECT_NE(why.find("RescaleIntercept -1024"), std::string::npos) << why;
    EXPECT_NE(why.find("Modality CT"), std::string::npos) << why;
    EXPECT_EQ(colour_preset(layout.state), "ct-hu-skin-bone");
    EXPECT_EQ(layout.state["slice"]["window"], json::array({50.0, 350.0})) << "the soft-tissue window in HU";
    ASSERT_TRUE(layout.state["rects"].contains("units_ct_stored")) << layout.state["rects"];

    json events = {{{"type", "wait_idle"}}};
    scroll_controls_down(events);
    for (const json& e : click_on(layout.state, "units_ct_stored")) events.push_back(e);
    settle_and_shoot(events, dir, "corrected");
    events.push_back(key("Z", true));
    settle_and_shoot(events, dir, "undone");
    const ExplorerRun r = run_explorer(dir, {dir + "/series"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json corrected = read_json(dir + "/corrected.json"), undone = read_json(dir + "/undone.json");
    EXPECT_EQ(corrected["scene"]["volume"]["units"], "ct_stored");
    EXPECT_EQ(colour_preset(corrected), "ct-skin-bone");
    EXPECT_NE(corrected["slice"]["window"], layout.state["slice"]["window"]) << "the window follows the units";
    EXPECT_NE(corrected["message"]["text"].get<std::string>().find("Values set to CT numbers offset by 1024"), std::string::npos)
        << corrected["message"];
    EXPECT_NE(corrected["volume"]["units"]["why"].get<std::string>().find("as set"), std::string::npos);
    EXPECT_EQ(undone["scene"]["volume"]["units"], "auto");
    EXPECT_EQ(colour_preset(undone), "ct-hu-skin-bone");
    EXPECT_EQ(undone["slice"]["window"], layout.state["slice"]["window"]);
}

TEST(ExplorerOrientation, AnUnorientedFileSaysSoAndTheViewMenuFlipIsUndoable) {
    const std::string dir = test_folder("orientation_hint");
    const std::string path = write_unoriented_nrrd(dir);
    // Open the View menu at the end, so that the state dump holds its items' places.
    const ExplorerRun plain = run_explorer(dir, {path, "--screenshot", dir + "/opened.png"});
    ASSERT_EQ(plain.exit_code, 0) << plain.log;
    json open_menu = {{{"type", "wait_idle"}}};
    for (const json& e : click_on(plain.state, "menu_view")) open_menu.push_back(e);
    open_menu.push_back({{"type", "wait"}, {"frames", 3}});
    const ExplorerRun layout = run_explorer(dir, {path}, open_menu);
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const std::string hint = plain.state["message"]["text"].get<std::string>();
    EXPECT_NE(hint.find("top_down.nhdr states no orientation"), std::string::npos) << hint;
    EXPECT_EQ(plain.state["message"]["offer_flips"], true);
    EXPECT_TRUE(plain.state["rects"].contains("message_flip_si")) << "the message line offers the flips";
    ASSERT_TRUE(layout.state["rects"].contains("menu_flip_si")) << layout.state["rects"];

    json events = {{{"type", "wait_idle"}}};
    settle_and_shoot(events, dir, "first");
    for (const json& e : click_on(plain.state, "menu_view")) events.push_back(e);
    events.push_back({{"type", "wait"}, {"frames", 3}});
    for (const json& e : click_on(layout.state, "menu_flip_si")) events.push_back(e);
    events.push_back({{"type", "wait"}, {"frames", 10}});
    settle_and_shoot(events, dir, "flipped");
    events.push_back(key("Z", true));
    events.push_back({{"type", "wait"}, {"frames", 10}});
    settle_and_shoot(events, dir, "undone");
    const ExplorerRun r = run_explorer(dir, {path}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json flipped = read_json(dir + "/flipped.json"), undone = read_json(dir + "/undone.json");
    EXPECT_EQ(flipped["scene"]["volume"]["orientation"], "LPI") << flipped["message"];
    EXPECT_EQ(flipped["volume"]["anatomical"], true);
    EXPECT_EQ(flipped["message"]["offer_flips"], false) << "the hint goes with the next message";
    EXPECT_EQ(undone["scene"]["volume"]["orientation"], "") << undone["message"];
    EXPECT_EQ(undone["volume"]["anatomical"], false);
    EXPECT_NE(undone["message"]["text"].get<std::string>().find("Back to the file's own geometry"), std::string::npos)
        << undone["message"];
    const auto render = rect_of(plain.state, "render");
    const Image first = read_image(dir + "/first.png");
    EXPECT_GT(diff_in_rect(first, read_image(dir + "/flipped.png"), render).total, 50) << "the flip turns the render";
    EXPECT_EQ(diff_in_rect(first, read_image(dir + "/undone.png"), render).total, 0) << "undo returns to the first image";
    EXPECT_EQ(undone["scene"]["camera"], read_json(dir + "/first.json")["scene"]["camera"]);
}

}  // namespace
}  // namespace vs::testing
