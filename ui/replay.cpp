// A replay frame's input as input-queue events, with GLFW's key codes.
#include "replay.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>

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

void queue_replay_input(const ReplayInput& input, InputQueue& q) {
    if (input.mouse_x >= 0.0f || input.mouse_y >= 0.0f) q.move(glm::vec2(input.mouse_x, input.mouse_y));
    auto modifiers = [&](bool down) {
        if (input.shift == down) q.key(GLFW_KEY_LEFT_SHIFT, down, true);
        if (input.ctrl == down) q.key(GLFW_KEY_LEFT_CONTROL, down, true);
    };
    modifiers(true);
    if (input.release) q.key(glfw_key(*input.release), false);
    if (input.press) q.key(glfw_key(*input.press), true);
    if (input.tap) {
        q.key(glfw_key(*input.tap), true);
        q.key(glfw_key(*input.tap), false);
    }
    for (int b = 0; b < 3; ++b)
        if (b != input.click) q.button(b, input.down[b]);
    if (input.click >= 0) {
        q.button(input.click, true);
        q.button(input.click, false);
    }
    modifiers(false);
    for (const char* s = input.text.c_str(); *s;) {
        unsigned int c = 0;
        const int n = ImTextCharFromUtf8(&c, s, nullptr);
        if (n <= 0) break;
        q.character(c);
        s += n;
    }
    if (input.wheel != 0.0f) q.wheel(glm::vec2(0.0f, input.wheel));
}

}  // namespace vs::ui
