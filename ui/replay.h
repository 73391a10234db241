// Writing a replay's input (ui/session/replay_script.h) into ImGui's IO, exactly where the
// platform backend writes real input.
#pragma once

#include <imgui.h>

#include "ui/session/replay_script.h"

namespace vs::ui {

// The GLFW key code of a replay key.
int glfw_key(const ReplayKey& key);

// After the platform backend's NewFrame and before ImGui::NewFrame: the backend has just
// written the real (absent) input; the replay's wins.
void write_replay_input(const ReplayInput& input, ImGuiIO& io);

}  // namespace vs::ui
