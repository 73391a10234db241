// What the explorer tells a new user about the values and the orientation of the file just
// opened, under Xvfb: a calibrated CT series is called HU with the file's statement in the
// information pane, and its correction re-chooses the maps and windows, undoably.
#include <gtest/gtest.h>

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
    settle_and_record(events, dir, "corrected");
    events.push_back(key("Z", true));
    settle_and_record(events, dir, "undone");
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

}  // namespace
}  // namespace vs::testing
