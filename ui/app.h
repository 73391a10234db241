// The explorer application: the GLFW window, Dear ImGui set-up, the frame loop, drag and drop,
// and the headless modes (replay, screenshot, state dump) the tests drive.
#pragma once

#include <string>

#include "ui/explorer.h"

namespace vs::ui {

struct AppOptions {
    ExplorerOptions explorer;
    int width = 1400, height = 900;  // window size in screen coordinates
    std::string replay;              // events to play (ui/replay.h)
    std::string screenshot;          // write the window's pixels here, then exit
    std::string state;               // write Explorer::state_json here at exit
    double timeout_s = 300.0;        // headless runs give up after this long
    float ui_scale = 0.0f;           // text and widget scale; 0: the monitor's content scale
};

// Runs until the window closes (or, headless, until the replay and screenshot are done).
// Returns the process exit code; problems are reported on stderr as one line.
int run_app(const AppOptions& options);

}  // namespace vs::ui
