// Serving the small phantom scene to the explorer, and comparing with a local open.
#include "remote_ui_helpers.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/util/image_io.h"

namespace vs::testing {

ConnectedLayout connect_to_small_scene(const std::string& dir) {
    write_small_scene(dir + "/small.vseeds.json", 0.2, false);
    ConnectedLayout c;
    c.server = std::make_unique<server_test::ServerProcess>(
        std::vector<std::string>{dir + "/small.vseeds.json", "--listen", "127.0.0.1:0"});
    if (!c.server->started()) return c;
    c.address = "127.0.0.1:" + std::to_string(c.server->port());
    c.layout = run_explorer(dir, {"--connect", c.address, "--screenshot", dir + "/layout.png"});
    return c;
}

RegionDiff against_local_open(const std::string& dir, const std::string& name, const nlohmann::json& state,
                              const std::string& screenshot) {
    const std::string scene_path = dir + "/local_" + name + ".vseeds.json", local_png = dir + "/local_" + name + ".png";
    std::ofstream(scene_path) << state["scene"].dump(2);
    const ExplorerRun local = run_explorer(dir, {scene_path, "--screenshot", local_png});
    EXPECT_EQ(local.exit_code, 0) << local.log;
    std::vector<Disc> outlines;
    if (!state["seeds"].empty()) outlines.push_back(outline_of(seed_on_screen(state, 0)));
    return diff_in_rect(read_image(screenshot), read_image(local_png), rect_of(state, "render"), outlines);
}

}  // namespace vs::testing
