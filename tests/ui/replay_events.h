// Replay events for the input-queue and quit tests: taps and stalls within one frame, and a
// layout run (the plain keys, clicks, drags and settles are in ui_test_helpers.h).
#pragma once

#include <array>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ui_test_helpers.h"

namespace vs::testing {

inline const nlohmann::json kPark = {{"type", "move"}, {"x", 20}, {"y", 740}, {"shift", false}, {"ctrl", false}};

// A key pressed and released within one frame, as a quick tap during a slow frame arrives.
inline nlohmann::json tap(const char* k, bool ctrl = false, bool shift = false) {
    return {{"type", "tap"}, {"key", k}, {"ctrl", ctrl}, {"shift", shift}};
}

// Makes the frame it fires in take `ms` milliseconds.
inline nlohmann::json stall(double ms) { return {{"type", "stall"}, {"ms", ms}}; }

// A screenshot run of `scene` whose state dump gives the layout later replays click by.
inline ExplorerRun layout_run(const std::string& dir, const std::string& scene) {
    const ExplorerRun r = run_explorer(dir, {scene, "--screenshot", dir + "/layout.png"});
    EXPECT_EQ(r.exit_code, 0) << r.log;
    return r;
}

}  // namespace vs::testing
