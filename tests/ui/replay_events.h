// Replay events the UI tests build their scripts from: keys, taps, clicks, drags, and a settle
// that parks the cursor, waits for the explorer to go idle and records a screenshot and state.
#pragma once

#include <array>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ui_test_helpers.h"

namespace vs::testing {

inline const nlohmann::json kPark = {{"type", "move"}, {"x", 20}, {"y", 740}, {"shift", false}, {"ctrl", false}};

// A key pressed for one frame and released the next, with its modifiers held during the press.
inline nlohmann::json key(const char* k, bool ctrl = false, bool shift = false) {
    return {{"type", "key"}, {"key", k}, {"ctrl", ctrl}, {"shift", shift}};
}

// A key pressed and released within one frame, as a quick tap during a slow frame arrives.
inline nlohmann::json tap(const char* k, bool ctrl = false, bool shift = false) {
    return {{"type", "tap"}, {"key", k}, {"ctrl", ctrl}, {"shift", shift}};
}

// Makes the frame it fires in take `ms` milliseconds.
inline nlohmann::json stall(double ms) { return {{"type", "stall"}, {"ms", ms}}; }

inline void click(nlohmann::json& events, std::array<float, 2> p, nlohmann::json modifiers = nlohmann::json::object()) {
    events.push_back(at(p, modifiers));
    events.push_back({{"type", "down"}, {"button", 0}});
    events.push_back({{"type", "up"}, {"button", 0}});
}

inline void drag(nlohmann::json& events, std::array<float, 2> from, std::array<float, 2> to) {
    events.push_back(at(from));
    events.push_back({{"type", "down"}, {"button", 0}});
    for (int i = 1; i <= 8; ++i)
        events.push_back(at({from[0] + (to[0] - from[0]) * i / 8.0f, from[1] + (to[1] - from[1]) * i / 8.0f}));
    events.push_back({{"type", "up"}, {"button", 0}});
}

// Parks the cursor, waits for the explorer to settle and takes a screenshot named `name`.
inline void settle_and_shoot(nlohmann::json& events, const std::string& dir, const std::string& name) {
    events.push_back(kPark);
    events.push_back({{"type", "wait"}, {"frames", 3}});
    events.push_back({{"type", "wait_idle"}});
    events.push_back({{"type", "screenshot"}, {"path", dir + "/" + name + ".png"}});
    events.push_back({{"type", "state"}, {"path", dir + "/" + name + ".json"}});
}

inline nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in, nullptr, false);
}

// A screenshot run of `scene` whose state dump gives the layout later replays click by.
inline ExplorerRun layout_run(const std::string& dir, const std::string& scene) {
    const ExplorerRun r = run_explorer(dir, {scene, "--screenshot", dir + "/layout.png"});
    EXPECT_EQ(r.exit_code, 0) << r.log;
    return r;
}

}  // namespace vs::testing
