// The input queue's frames: events in arrival order, split where a frame would lose one.
#include "input_queue.h"

#include <algorithm>

namespace vs::ui {

void InputQueue::key(int code, bool down, bool modifier) {
    if (!valid_key(code) || tail_.keys[std::size_t(code)] == down) return;
    tail_.keys[std::size_t(code)] = down;
    events_.push_back({Kind::key, code, down, modifier});
}

void InputQueue::character(unsigned int c) {
    if (c == 0) return;
    Event e{Kind::character};
    e.character = c;
    events_.push_back(e);
}

void InputQueue::button(int b, bool down) {
    if (!valid_button(b) || tail_.buttons[std::size_t(b)] == down) return;
    tail_.buttons[std::size_t(b)] = down;
    events_.push_back({Kind::button, b, down});
}

// A move means the pointer is over the window (or held by a button outside it).
void InputQueue::move(glm::vec2 p) {
    if (tail_.pointer == p && tail_.inside) return;
    tail_.pointer = p;
    tail_.inside = true;
    Event e{Kind::move};
    e.value = p;
    events_.push_back(e);
}

void InputQueue::wheel(glm::vec2 d) {
    if (d == glm::vec2(0.0f)) return;
    Event e{Kind::wheel};
    e.value = d;
    events_.push_back(e);
}

void InputQueue::pointer_inside(bool inside) {
    if (tail_.inside == inside) return;
    tail_.inside = inside;
    events_.push_back({Kind::enter, 0, inside});
}

InputFrame InputQueue::next_frame() {
    InputFrame frame;
    std::bitset<kInputKeyCodes> keys_touched;
    std::array<bool, kInputButtons> buttons_touched{};
    bool pressed = false;  // a key that is no modifier went down this frame
    while (!events_.empty()) {
        const Event& e = events_.front();
        if (e.kind == Kind::key) {
            const auto k = std::size_t(e.code);
            if (keys_touched[k] || (e.down && !e.modifier && pressed)) break;
            keys_touched[k] = true;
            pressed = pressed || (e.down && !e.modifier);
            delivered_.keys[k] = e.down;
            frame.keys.emplace_back(e.code, e.down);
        } else if (e.kind == Kind::button) {
            const auto b = std::size_t(e.code);
            if (buttons_touched[b]) break;
            buttons_touched[b] = true;
            delivered_.buttons[b] = e.down;
            frame.button_changed = true;
        } else if (e.kind == Kind::move || e.kind == Kind::enter) {
            if (frame.button_changed) break;
            if (e.kind == Kind::move) delivered_.pointer = e.value;
            delivered_.inside = e.kind == Kind::move || e.down;
        } else if (e.kind == Kind::character) {
            frame.characters.push_back(e.character);
        } else {
            frame.wheel += e.value;
        }
        events_.pop_front();
    }
    frame.buttons = delivered_.buttons;
    const bool held = std::any_of(frame.buttons.begin(), frame.buttons.end(), [](bool b) { return b; });
    if (delivered_.inside || held) frame.pointer = delivered_.pointer;
    return frame;
}

}  // namespace vs::ui
