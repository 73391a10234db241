// The Open dialog end to end: Ctrl+O browses the session's folder, a volume file and a DICOM
// folder are each selected (their preview shows) and opened.
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "dicom_fixture.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

void write_ball(const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    for (int k = 0; k < 32; ++k)
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) out.put(char(std::hypot(i - 15.5, j - 15.5, k - 15.5) < 12.0 ? 200 : 0));
}

json click_at(const std::array<float, 2>& p) {
    return json::array({{{"type", "move"}, {"x", p[0]}, {"y", p[1]}}, {{"type", "down"}, {"button", 0}},
                        {{"type", "up"}, {"button", 0}}});
}

// Opens the dialog, selects `entry`, waits for its preview, dumps the state, then presses Open.
ExplorerRun browse_and_open(const std::string& dir, const std::string& entry, const json& layout) {
    json events = {{{"type", "wait_idle"}}, {{"type", "key"}, {"key", "O"}, {"ctrl", true}}, {{"type", "wait"}, {"frames", 5}}};
    for (const json& e : click_at(centre_of(layout, "browser:" + entry))) events.push_back(e);
    events.push_back({{"type", "wait"}, {"frames", 40}});
    events.push_back({{"type", "state"}, {"path", dir + "/selected.json"}});
    events.push_back({{"type", "screenshot"}, {"path", dir + "/browser.png"}});
    for (const json& e : click_at(centre_of(layout, "browser_open"))) events.push_back(e);
    events.push_back({{"type", "wait"}, {"frames", 10}});
    events.push_back({{"type", "wait_idle"}});
    return run_explorer(dir, {dir + "/small.vseeds.json"}, events);
}

TEST(ExplorerOpenDialog, OpensAVolumeFileAndADicomFolder) {
    const std::string dir = test_folder("file_browser");
    write_small_scene(dir + "/small.vseeds.json");
    write_ball(dir + "/ball_32x32x32_uint8.raw");
    write_dicom_series(dir + "/series", 6);
    std::ofstream(dir + "/notes.txt") << "not a volume";
    // Where the dialog draws its entries: a first run opens it and dumps the state.
    const json open_only = {{{"type", "wait_idle"}}, {{"type", "key"}, {"key", "O"}, {"ctrl", true}},
                            {{"type", "wait"}, {"frames", 5}}};
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json"}, open_only);
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const json& rects = layout.state["rects"];
    ASSERT_TRUE(rects.contains("browser:ball_32x32x32_uint8.raw")) << rects;
    ASSERT_TRUE(rects.contains("browser:series")) << "the DICOM folder is listed";
    EXPECT_FALSE(rects.contains("browser:notes.txt")) << "the filter shows only what the loaders read";

    const ExplorerRun volume = browse_and_open(dir, "ball_32x32x32_uint8.raw", layout.state);
    ASSERT_EQ(volume.exit_code, 0) << volume.log;
    EXPECT_EQ(volume.state["volume"]["dims"], json({32, 32, 32})) << volume.state["message"];

    const ExplorerRun dicom = browse_and_open(dir, "series", layout.state);
    ASSERT_EQ(dicom.exit_code, 0) << dicom.log;
    EXPECT_EQ(dicom.state["volume"]["dims"], json({16, 16, 6})) << dicom.state["message"];
    EXPECT_FALSE(dicom.state["message"]["error"].get<bool>()) << dicom.state["message"];
}

}  // namespace
}  // namespace vs::testing
