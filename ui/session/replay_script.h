// Recorded-input playback for headless tests: a JSON list of timed mouse, key, text and file
// events, stepped once a frame into the input the explorer sees that frame (ui/replay.h writes
// it into ImGui's IO, exactly where the platform backend writes real input).
//
// [{"type": "move", "x": 300, "y": 200}, {"type": "down", "button": 0}, {"type": "up"},
//  {"type": "key", "key": "C", "ctrl": false}, {"type": "wheel", "dy": 1}, {"type": "text", "text": "a"},
//  {"type": "drop", "path": "x.raw"}, {"type": "wait_idle"}, {"type": "wait", "frames": 5},
//  {"type": "wait_file", "path": "go"},
//  {"type": "screenshot", "path": "a.png"}, {"type": "state", "path": "a.json"},
//  {"type": "tap", "key": "Z", "ctrl": true}, {"type": "click", "button": 0}, {"type": "stall", "ms": 300},
//  {"type": "close"}]
// Any event may carry "t" (seconds since the start: it waits until then) and "shift"/"ctrl"
// (held from that event on; for a key or a tap, during that press only). Each event takes at
// least one frame; a key press takes two. A tap (a key) and a click (a button) are pressed and
// released within one frame, as a quick tap arrives during a slow frame; a stall makes its frame
// take that long; close asks to close the window, as the window manager's close button does;
// wait_file waits until the path exists (a test's signal that it did something outside).
// The app feeds all of it through the same input queue as real input (ui/session/input_queue.h).
// Numbers are checked, not cast: "frames" is an integer from 1 to 1000000, "button" 0 to 2, and
// "t", "x", "y", "dy" finite numbers of at most 1e9 in size.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vs::ui {

// A key a replay can press: a letter (upper case) or digit, or one of the named keys.
enum class NamedKey { Delete, Escape, Enter, Tab, Backspace, Space };
struct ReplayKey {
    char ascii = 0;  // 'A'-'Z' or '0'-'9'; 0 for a named key
    NamedKey named = NamedKey::Delete;
};

// Letters, digits, "Delete", "Escape", "Enter", "Tab", "Backspace", "Space"; nullopt when unknown.
std::optional<ReplayKey> parse_replay_key(const std::string& name);

struct ReplayEvent {
    std::string type;
    double t = -1.0;
    float x = 0.0f, y = 0.0f;
    bool has_pos = false;
    int button = 0;
    float dy = 0.0f;
    std::optional<ReplayKey> key;
    int frames = 1;
    int shift = -1, ctrl = -1;  // -1: unchanged
    std::string text;           // text, drop, wait_file, screenshot and state paths
    double ms = 0.0;            // a stall's length
};

// Throws std::runtime_error saying what is wrong with the event.
ReplayEvent parse_replay_event(const nlohmann::json& j);

// The replay's input for one frame and what the app must do on its behalf.
struct ReplayInput {
    float mouse_x = -1.0f, mouse_y = -1.0f;
    bool down[3] = {false, false, false};
    bool shift = false, ctrl = false;
    float wheel = 0.0f;
    std::string text;                      // typed this frame
    std::optional<ReplayKey> press, release;
    std::optional<ReplayKey> tap;          // pressed and released this frame
    int click = -1;                        // a button pressed and released this frame
    double stall_ms = 0.0;                 // the app makes this frame take this long
    bool close = false;                    // the window is asked to close
    std::vector<std::string> drops;
    std::string screenshot, state;
};

class Replay {
public:
    // Reads the script; throws std::runtime_error naming the file and the bad event.
    explicit Replay(const std::string& path);
    explicit Replay(std::vector<ReplayEvent> events) : events_(std::move(events)) {}

    // Once per frame: fires the event that is due. `idle` says whether the explorer had nothing
    // left to do at the end of the previous frame.
    ReplayInput advance(double now, bool idle);
    bool finished() const { return next_ >= events_.size() && !release_key_; }
    // The event the replay is waiting on, for a timeout message.
    std::string waiting_on() const;

private:
    void fire(const ReplayEvent& e, ReplayInput& input);

    std::vector<ReplayEvent> events_;
    std::size_t next_ = 0;
    double start_ = -1.0;
    int frames_left_ = 0;     // of a "wait"
    int idle_frames_ = 0;     // consecutive idle frames seen by a "wait_idle"
    float mouse_x_ = -1.0f, mouse_y_ = -1.0f;
    bool down_[3] = {false, false, false};
    bool shift_ = false, ctrl_ = false;
    std::optional<ReplayKey> release_key_;  // a key pressed last frame, released this one
    bool key_restore_shift_ = false, key_restore_ctrl_ = false;  // modifiers after that release
    bool restore_after_tap_ = false;  // a tap's modifiers are restored once its frame is out
};

}  // namespace vs::ui
