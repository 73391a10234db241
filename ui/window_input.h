// The window's input: GLFW's key, character, button, pointer, wheel and drop callbacks feed the
// input queue (ui/session/input_queue.h), and each frame's share of it is written into ImGui's IO
// in place of what the platform backend writes (docs/explorer.md, "Input").
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

#include "ui/session/input_queue.h"

struct GLFWwindow;

namespace vs::ui {

struct WindowInput {
    InputQueue queue;
    std::vector<std::string> drops;
};

// True for the shift, control, alt and super keys (GLFW key codes).
bool is_modifier_key(int glfw_key);

// Points the window at `input` and installs the callbacks; call after ImGui_ImplGlfw_InitForOpenGL
// with install_callbacks = false (focus and pointer-enter are passed on to the backend).
// Null detaches the input (the callbacks then drop what arrives).
void attach_window_input(GLFWwindow* window, WindowInput* input);

// After the platform backend's NewFrame and before ImGui::NewFrame: the frame's keys, characters,
// buttons, wheel and pointer, and the modifier flags that follow from the keys.
void write_input_frame(const InputFrame& frame, ImGuiIO& io);

}  // namespace vs::ui
