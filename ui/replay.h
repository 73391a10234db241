// Recorded-input playback for headless tests: a JSON list of timed mouse, key, text and file
// events written into ImGui's IO each frame, exactly where the platform backend writes real input.
//
// [{"type": "move", "x": 300, "y": 200}, {"type": "down", "button": 0}, {"type": "up"},
//  {"type": "key", "key": "C", "ctrl": false}, {"type": "wheel", "dy": 1}, {"type": "text", "text": "a"},
//  {"type": "drop", "path": "x.raw"}, {"type": "wait_idle"}, {"type": "wait", "frames": 5},
//  {"type": "screenshot", "path": "a.png"}, {"type": "state", "path": "a.json"}]
// Any event may carry "t" (seconds since the start: it waits until then) and "shift"/"ctrl"
// (held from that event on; for a key, during that press only). Each event takes at least one frame; a key press takes two.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

namespace vs::ui {

struct ReplayEvent {
    std::string type;
    double t = -1.0;
    float x = 0.0f, y = 0.0f;
    bool has_pos = false;
    int button = 0;
    float dy = 0.0f;
    int key = -1;
    int frames = 1;
    int shift = -1, ctrl = -1;  // -1: unchanged
    std::string text;           // text, drop, screenshot and state paths
};

// What the app must do this frame on the replay's behalf.
struct ReplayActions {
    std::vector<std::string> drops;
    std::string screenshot, state;
};

class Replay {
public:
    // Reads the script; throws std::runtime_error naming the file and the bad event.
    explicit Replay(const std::string& path);

    // Once per frame, after the platform backend's NewFrame and before ImGui::NewFrame:
    // fires the events that are due and writes the replay's input state into `io`. `idle` says
    // whether the explorer had nothing left to do at the end of the previous frame.
    ReplayActions advance(ImGuiIO& io, double now, bool idle);
    bool finished() const { return next_ >= events_.size() && release_key_ < 0; }
    // The event the replay is waiting on, for a timeout message.
    std::string waiting_on() const;

private:
    std::vector<ReplayEvent> events_;
    std::size_t next_ = 0;
    double start_ = -1.0;
    int frames_left_ = 0;     // of a "wait"
    int idle_frames_ = 0;     // consecutive idle frames seen by a "wait_idle"
    ImVec2 mouse_{-1.0f, -1.0f};
    bool down_[3] = {false, false, false};
    bool shift_ = false, ctrl_ = false;
    int release_key_ = -1;    // a key pressed last frame, released this one
    bool key_restore_shift_ = false, key_restore_ctrl_ = false;  // modifiers after that release
};

// The GLFW key code for a name: letters, digits, "Delete", "Escape", "Enter", "Tab", "Backspace",
// "Space"; -1 when unknown.
int replay_key_code(const std::string& name);

}  // namespace vs::ui
