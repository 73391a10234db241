// Parsing and stepping through a replay script.
#include "replay_script.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "core/util/json_depth.h"

namespace vs::ui {

using nlohmann::json;

std::optional<ReplayKey> parse_replay_key(const std::string& name) {
    if (name.size() == 1) {
        const char c = char(std::toupper(static_cast<unsigned char>(name[0])));
        if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) return ReplayKey{c};
    }
    constexpr std::pair<const char*, NamedKey> kNamed[] = {
        {"Delete", NamedKey::Delete}, {"Escape", NamedKey::Escape},       {"Enter", NamedKey::Enter},
        {"Tab", NamedKey::Tab},       {"Backspace", NamedKey::Backspace}, {"Space", NamedKey::Space}};
    for (const auto& [n, key] : kNamed)
        if (name == n) return ReplayKey{0, key};
    return std::nullopt;
}

namespace {

// An integer field within [lo, hi]: nlohmann's get<int>() of 1e10 or 2.5 converts silently
// (1e10 overflows), so the number is checked as a double first.
int integer_field(const json& j, const char* key, int lo, int hi) {
    const json& v = j.at(key);
    const double d = v.is_number() ? v.get<double>() : std::nan("");
    if (!(d >= lo && d <= hi) || d != std::floor(d))
        throw std::runtime_error(std::string("\"") + key + "\" must be an integer from " + std::to_string(lo) + " to " +
                                 std::to_string(hi) + ", got " + v.dump());
    return int(d);
}

// A number field that must be finite (a time, a position, a wheel step).
double finite_field(const json& j, const char* key) {
    const json& v = j.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > 1e9)
        throw std::runtime_error(std::string("\"") + key + "\" must be a number of at most 1e9, got " + v.dump());
    return v.get<double>();
}

constexpr int kMaxWaitFrames = 1000000;  // about 4.6 hours at 60 frames a second

}  // namespace

ReplayEvent parse_replay_event(const json& j) {
    ReplayEvent e;
    e.type = j.at("type").get<std::string>();
    if (j.contains("t")) e.t = finite_field(j, "t");
    if (j.contains("x") || j.contains("y")) {
        e.x = float(finite_field(j, "x"));
        e.y = float(finite_field(j, "y"));
        e.has_pos = true;
    }
    if (j.contains("button")) e.button = integer_field(j, "button", 0, 2);
    if (j.contains("dy")) e.dy = float(finite_field(j, "dy"));
    if (j.contains("frames")) e.frames = integer_field(j, "frames", 1, kMaxWaitFrames);
    if (j.contains("shift")) e.shift = j["shift"].get<bool>() ? 1 : 0;
    if (j.contains("ctrl")) e.ctrl = j["ctrl"].get<bool>() ? 1 : 0;
    if (j.contains("ms")) e.ms = j["ms"].get<double>();
    for (const char* k : {"text", "path"})
        if (j.contains(k)) e.text = j[k].get<std::string>();
    if (e.type == "key" || e.type == "tap") {
        e.key = parse_replay_key(j.at("key").get<std::string>());
        if (!e.key) throw std::runtime_error("unknown key \"" + j["key"].get<std::string>() + "\"");
    }
    constexpr const char* kTypes[] = {"move", "down", "up", "wheel", "key", "text", "drop",
                                   "wait_idle", "wait", "wait_file", "screenshot", "state", "tap", "click", "stall",
                                   "close"};
    if (std::find(std::begin(kTypes), std::end(kTypes), e.type) == std::end(kTypes))
        throw std::runtime_error("unknown event type \"" + e.type + "\"");
    if (e.button < 0 || e.button > 2) throw std::runtime_error("button must be 0, 1 or 2");
    if (e.type == "stall" && !(e.ms > 0.0 && e.ms <= 60000.0))
        throw std::runtime_error("a stall needs \"ms\" between 0 and 60000");
    if ((e.type == "drop" || e.type == "screenshot" || e.type == "state" || e.type == "wait_file") && e.text.empty())
        throw std::runtime_error("a " + e.type + " event needs a \"path\"");
    return e;
}

Replay::Replay(const std::string& path) {
    const JsonFile file = read_json_file(path);
    if (!file.value) throw std::runtime_error("the replay file " + path + " " + file.problem);
    const json& j = *file.value;
    if (!j.is_array()) throw std::runtime_error(path + ": a replay is a JSON array of events");
    for (std::size_t i = 0; i < j.size(); ++i) {
        try {
            events_.push_back(parse_replay_event(j[i]));
        } catch (const std::exception& e) {
            throw std::runtime_error(path + ": event " + std::to_string(i) + ": " + e.what());
        }
    }
}

std::string Replay::waiting_on() const {
    if (next_ >= events_.size()) return "the end";
    return "event " + std::to_string(next_) + " (" + events_[next_].type + ")";
}

void Replay::fire(const ReplayEvent& e, ReplayInput& input) {
    frames_left_ = 0;
    key_restore_shift_ = shift_;
    key_restore_ctrl_ = ctrl_;
    if (e.shift >= 0) shift_ = e.shift == 1;
    if (e.ctrl >= 0) ctrl_ = e.ctrl == 1;
    if (e.has_pos) {
        mouse_x_ = e.x;
        mouse_y_ = e.y;
    }
    if (e.type == "down") down_[e.button] = true;
    if (e.type == "up") down_[e.button] = false;
    if (e.type == "wheel") input.wheel += e.dy;
    if (e.type == "text") input.text = e.text;
    if (e.type == "drop") input.drops.push_back(e.text);
    if (e.type == "screenshot") input.screenshot = e.text;
    if (e.type == "state") input.state = e.text;
    if (e.type == "key") input.press = release_key_ = e.key;
    if (e.type == "tap") {
        input.tap = e.key;
        restore_after_tap_ = true;
    }
    if (e.type == "click") {
        input.click = e.button;
        down_[e.button] = false;
    }
    if (e.type == "stall") input.stall_ms = e.ms;
    if (e.type == "close") input.close = true;
}

ReplayInput Replay::advance(double now, bool idle) {
    ReplayInput input;
    if (start_ < 0.0) start_ = now;
    idle_frames_ = idle ? idle_frames_ + 1 : 0;
    if (release_key_) {
        input.release = std::exchange(release_key_, std::nullopt);
        shift_ = key_restore_shift_;
        ctrl_ = key_restore_ctrl_;
    } else if (next_ < events_.size()) {
        const ReplayEvent& e = events_[next_];
        bool fired = e.t < 0.0 || now - start_ >= e.t;
        if (fired && e.type == "wait") fired = ++frames_left_ >= e.frames;
        if (fired && e.type == "wait_idle") fired = idle_frames_ >= 2;
        // A stat a frame: how a test tells the replay that something outside it has happened.
        if (fired && e.type == "wait_file") fired = std::filesystem::exists(e.text);
        if (fired) {
            ++next_;
            fire(e, input);
        }
    }
    input.mouse_x = mouse_x_;
    input.mouse_y = mouse_y_;
    std::copy(std::begin(down_), std::end(down_), std::begin(input.down));
    input.shift = shift_;
    input.ctrl = ctrl_;
    if (std::exchange(restore_after_tap_, false)) {
        shift_ = key_restore_shift_;
        ctrl_ = key_restore_ctrl_;
    }
    return input;
}

}  // namespace vs::ui
