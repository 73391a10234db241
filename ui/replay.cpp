// Parsing and stepping through a replay script.
#include "replay.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

namespace vs::ui {
namespace {

using nlohmann::json;

ReplayEvent parse_event(const json& j) {
    ReplayEvent e;
    e.type = j.at("type").get<std::string>();
    if (j.contains("t")) e.t = j["t"].get<double>();
    if (j.contains("x") || j.contains("y")) {
        e.x = j.at("x").get<float>();
        e.y = j.at("y").get<float>();
        e.has_pos = true;
    }
    if (j.contains("button")) e.button = j["button"].get<int>();
    if (j.contains("dy")) e.dy = j["dy"].get<float>();
    if (j.contains("frames")) e.frames = std::max(j["frames"].get<int>(), 1);
    if (j.contains("shift")) e.shift = j["shift"].get<bool>() ? 1 : 0;
    if (j.contains("ctrl")) e.ctrl = j["ctrl"].get<bool>() ? 1 : 0;
    for (const char* k : {"text", "path"})
        if (j.contains(k)) e.text = j[k].get<std::string>();
    if (e.type == "key") {
        e.key = replay_key_code(j.at("key").get<std::string>());
        if (e.key < 0) throw std::runtime_error("unknown key \"" + j["key"].get<std::string>() + "\"");
    }
    static const char* kTypes[] = {"move", "down", "up", "wheel", "key", "text", "drop",
                                   "wait_idle", "wait", "screenshot", "state"};
    if (std::find(std::begin(kTypes), std::end(kTypes), e.type) == std::end(kTypes))
        throw std::runtime_error("unknown event type \"" + e.type + "\"");
    if (e.button < 0 || e.button > 2) throw std::runtime_error("button must be 0, 1 or 2");
    if ((e.type == "drop" || e.type == "screenshot" || e.type == "state") && e.text.empty())
        throw std::runtime_error("a " + e.type + " event needs a \"path\"");
    return e;
}

}  // namespace

int replay_key_code(const std::string& name) {
    if (name.size() == 1) {
        const char c = char(std::toupper(static_cast<unsigned char>(name[0])));
        if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) return c;  // GLFW uses ASCII for these
    }
    static const std::pair<const char*, int> kNamed[] = {
        {"Delete", GLFW_KEY_DELETE}, {"Escape", GLFW_KEY_ESCAPE}, {"Enter", GLFW_KEY_ENTER},
        {"Tab", GLFW_KEY_TAB},       {"Backspace", GLFW_KEY_BACKSPACE}, {"Space", GLFW_KEY_SPACE}};
    for (const auto& [n, code] : kNamed)
        if (name == n) return code;
    return -1;
}

Replay::Replay(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read the replay file " + path);
    const json j = json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_array()) throw std::runtime_error(path + ": a replay is a JSON array of events");
    for (std::size_t i = 0; i < j.size(); ++i) {
        try {
            events_.push_back(parse_event(j[i]));
        } catch (const std::exception& e) {
            throw std::runtime_error(path + ": event " + std::to_string(i) + ": " + e.what());
        }
    }
}

std::string Replay::waiting_on() const {
    if (next_ >= events_.size()) return "the end";
    return "event " + std::to_string(next_) + " (" + events_[next_].type + ")";
}

ReplayActions Replay::advance(ImGuiIO& io, double now, bool idle) {
    ReplayActions actions;
    if (start_ < 0.0) start_ = now;
    idle_frames_ = idle ? idle_frames_ + 1 : 0;
    if (release_key_ >= 0) {
        io.KeysDown[release_key_] = false;
        release_key_ = -1;
        shift_ = key_restore_shift_;
        ctrl_ = key_restore_ctrl_;
    } else if (next_ < events_.size()) {
        const ReplayEvent& e = events_[next_];
        bool fired = e.t < 0.0 || now - start_ >= e.t;
        if (fired && e.type == "wait") fired = ++frames_left_ >= e.frames;
        if (fired && e.type == "wait_idle") fired = idle_frames_ >= 2;
        if (fired) {
            frames_left_ = 0;
            ++next_;
            key_restore_shift_ = shift_;
            key_restore_ctrl_ = ctrl_;
            if (e.shift >= 0) shift_ = e.shift == 1;
            if (e.ctrl >= 0) ctrl_ = e.ctrl == 1;
            if (e.has_pos) mouse_ = ImVec2(e.x, e.y);
            if (e.type == "down") down_[e.button] = true;
            if (e.type == "up") down_[e.button] = false;
            if (e.type == "wheel") io.MouseWheel += e.dy;
            if (e.type == "text") io.AddInputCharactersUTF8(e.text.c_str());
            if (e.type == "drop") actions.drops.push_back(e.text);
            if (e.type == "screenshot") actions.screenshot = e.text;
            if (e.type == "state") actions.state = e.text;
            if (e.type == "key") {
                io.KeysDown[e.key] = true;
                release_key_ = e.key;
            }
        }
    }
    // The backend has just written the real (absent) input; the replay's state wins.
    io.MousePos = mouse_;
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = down_[b];
    io.KeyShift = shift_;
    io.KeyCtrl = ctrl_;
    io.KeysDown[GLFW_KEY_LEFT_SHIFT] = shift_;
    io.KeysDown[GLFW_KEY_LEFT_CONTROL] = ctrl_;
    return actions;
}

}  // namespace vs::ui
