// A replay frame's input as ImGui input events, with GLFW's key codes.
#include "replay.h"

#include <GLFW/glfw3.h>

namespace vs::ui {

int glfw_key(const ReplayKey& key) {
    if (key.ascii) return key.ascii;  // GLFW uses ASCII for letters and digits
    switch (key.named) {
        case NamedKey::Delete: return GLFW_KEY_DELETE;
        case NamedKey::Escape: return GLFW_KEY_ESCAPE;
        case NamedKey::Enter: return GLFW_KEY_ENTER;
        case NamedKey::Tab: return GLFW_KEY_TAB;
        case NamedKey::Backspace: return GLFW_KEY_BACKSPACE;
        case NamedKey::Space: return GLFW_KEY_SPACE;
    }
    return GLFW_KEY_UNKNOWN;
}

void write_replay_input(const ReplayInput& input, ImGuiIO& io) {
    if (input.release) io.KeysDown[glfw_key(*input.release)] = false;
    if (input.press) io.KeysDown[glfw_key(*input.press)] = true;
    io.MouseWheel += input.wheel;
    if (!input.text.empty()) io.AddInputCharactersUTF8(input.text.c_str());
    io.MousePos = ImVec2(input.mouse_x, input.mouse_y);
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = input.down[b];
    io.KeyShift = input.shift;
    io.KeyCtrl = input.ctrl;
    io.KeysDown[GLFW_KEY_LEFT_SHIFT] = input.shift;
    io.KeysDown[GLFW_KEY_LEFT_CONTROL] = input.ctrl;
}

}  // namespace vs::ui
