// The explorer's input queue: key, character, mouse-button, pointer and wheel events in the order
// the window reported them, handed out one frame's worth at a time so that no tap is lost
// however long a frame takes (docs/explorer.md, "Input"). No ImGui, GLFW or GL here: key codes
// are the platform's, passed through.
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

namespace vs::ui {

inline constexpr int kInputKeyCodes = 512;  // codes 0..511 (Dear ImGui 1.86's KeysDown); others are dropped
inline constexpr int kInputButtons = 5;     // Dear ImGui's mouse buttons

// What one frame delivers: the key transitions in order (each key at most once), the characters
// typed, the buttons' state, the wheel, and the pointer (nullopt: outside the window).
struct InputFrame {
    std::vector<std::pair<int, bool>> keys;  // code, down
    std::vector<unsigned int> characters;
    std::array<bool, kInputButtons> buttons{};
    glm::vec2 wheel{0.0f};
    std::optional<glm::vec2> pointer;
    bool button_changed = false;  // a button went down or up this frame
};

// Events are queued as they arrive and delivered by next_frame(). A frame takes events in order
// and stops before one that would make it lose something:
//  - a second transition of the same key or button (a press and its release go to separate
//    frames, so Dear ImGui, which sees only each frame's state, sees both);
//  - a second press of a key that is not a modifier (a shortcut after Return goes to the frame
//    after the one where Return ends a text field's editing);
//  - a pointer move after a button transition (the press is seen where it happened).
// Characters and wheel steps never stop a frame. Events that change nothing (a press of a key
// already down) are dropped when they arrive.
class InputQueue {
public:
    void key(int code, bool down, bool modifier = false);
    void character(unsigned int c);
    void button(int b, bool down);
    void move(glm::vec2 p);
    void wheel(glm::vec2 d);
    void pointer_inside(bool inside);

    InputFrame next_frame();
    bool empty() const { return events_.empty(); }

    // The state once every queued event is delivered: what a replay compares its own with.
    bool key_down_after(int code) const { return valid_key(code) && tail_.keys[std::size_t(code)]; }
    bool button_down_after(int b) const { return valid_button(b) && tail_.buttons[std::size_t(b)]; }
    std::optional<glm::vec2> pointer_after() const { return tail_.pointer; }

private:
    enum class Kind { key, character, button, move, wheel, enter };
    struct Event {
        Kind kind;
        int code = 0;  // key code or button
        bool down = false;
        bool modifier = false;
        unsigned int character = 0;
        glm::vec2 value{0.0f};  // pointer position or wheel step
    };
    struct State {
        std::bitset<kInputKeyCodes> keys;
        std::array<bool, kInputButtons> buttons{};
        std::optional<glm::vec2> pointer;
        bool inside = false;
    };
    static bool valid_key(int code) { return code >= 0 && code < kInputKeyCodes; }
    static bool valid_button(int b) { return b >= 0 && b < kInputButtons; }

    std::deque<Event> events_;
    State tail_;       // after every queued event
    State delivered_;  // after the last frame handed out
};

}  // namespace vs::ui
