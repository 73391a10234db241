// Running the explorer headless for the UI tests: scenes and volumes on disk, replay scripts,
// the state dump, and screenshot regions.
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/render/render_types.h"
#include "core/util/image.h"
#include "test_support.h"

namespace vs::testing {

// A fresh folder for one test under the build tree.
std::string test_folder(const std::string& name);

// A small head-phantom scene (fast to render) with one seed of radius 40 in a corner of the box,
// where there is nothing to see (or, without `corner_seed`, no seed and the matte off), and the
// matte's mn as given; written to `path`.
void write_small_scene(const std::string& path, double mn = 0.2, bool corner_seed = true);

struct ExplorerRun {
    int exit_code = -1;
    nlohmann::json state;  // the --state dump (null when it was not written)
    std::string log;       // stderr
};

// The path of the explorer's last render, from its state dump: nullopt before the first render
// or for a name that is no path.
inline std::optional<RenderPath> render_path(const nlohmann::json& state) {
    const nlohmann::json::json_pointer at("/render/path");
    if (!state.contains(at) || !state[at].is_string()) return std::nullopt;
    return parse_render_path(state[at].get<std::string>());
}

// Runs `vseeds ARGS --size 1100x750 --render-size 96 --state DIR/state.json` under xvfb-run,
// with `events` (if not null) written to DIR/events.json and passed as --replay.
ExplorerRun run_explorer(const std::string& dir, const std::vector<std::string>& args,
                 const nlohmann::json& events = nullptr);

// A replay "move" event to window point `p`, with any extra fields (modifier keys) in `extra`.
inline nlohmann::json at(const std::array<float, 2>& p, nlohmann::json extra = nlohmann::json::object()) {
    extra["type"] = "move";
    extra["x"] = p[0];
    extra["y"] = p[1];
    return extra;
}

// Drags from `from` to `to` in eight steps with the left button held.
inline void drag(nlohmann::json& events, std::array<float, 2> from, std::array<float, 2> to) {
    events.push_back(at(from));
    events.push_back({{"type", "down"}, {"button", 0}});
    for (int i = 1; i <= 8; ++i)
        events.push_back(at({from[0] + (to[0] - from[0]) * i / 8.0f, from[1] + (to[1] - from[1]) * i / 8.0f}));
    events.push_back({{"type", "up"}, {"button", 0}});
}

// A click of the left button at `p`, with any modifier keys in `modifiers`.
inline void click(nlohmann::json& events, std::array<float, 2> p, nlohmann::json modifiers = nlohmann::json::object()) {
    events.push_back(at(p, std::move(modifiers)));
    events.push_back({{"type", "down"}, {"button", 0}});
    events.push_back({{"type", "up"}, {"button", 0}});
}

// A recorded rectangle [x0, y0, x1, y1] (state["rects"][name]).
inline std::array<float, 4> rect_of(const nlohmann::json& state, const char* name) {
    return state.at("rects").at(name).get<std::array<float, 4>>();
}

// The centre of a recorded rectangle (state["rects"][name]).
std::array<float, 2> centre_of(const nlohmann::json& state, const std::string& name);

// A replay key press (a letter, digit or named key) with Ctrl and Shift held or not.
nlohmann::json key(const char* k, bool ctrl = false, bool shift = false);

// Parks the cursor at (20, 740), waits for the explorer to settle and writes DIR/NAME.png (a
// screenshot) and DIR/NAME.json (the state dump).
void settle_and_shoot(nlohmann::json& events, const std::string& dir, const std::string& name);

// A JSON file (a state dump); a discarded value when it cannot be read or parsed.
nlohmann::json read_json(const std::string& path);

// A disc, or with `inner` > 0 a ring (inner <= distance <= r), in window coordinates.
struct Disc {
    double x, y, r, inner = 0.0;
};

// The render view draws the selected seed's sphere outline: a ring of 2 px either side.
inline Disc outline_of(const Disc& seed) { return {seed.x, seed.y, seed.r + 2.0, std::max(seed.r - 2.0, 0.0)}; }

// Seed i of the state's scene as drawn in the render view: its projection's centre and the
// screen radius of its sphere, in window coordinates.
Disc seed_on_screen(const nlohmann::json& state, int i);

// Pixels of `a` and `b` inside rect [x0, y0, x1, y1] that differ by more than `tolerance` in
// any channel: per disc (a pixel counts for the first disc holding it) and outside them all.
struct RegionDiff {
    std::vector<int> in_disc;
    int outside = 0;
    int total = 0;
};
RegionDiff diff_in_rect(const Image& a, const Image& b, const std::array<float, 4>& rect,
                        const std::vector<Disc>& discs = {}, double tolerance = 2.5 / 255.0);

// A 16^3 NRRD in `dir` that states no orientation, a ball in its top half: upside down as it
// opens; returns its path.
std::string write_unoriented_nrrd(const std::string& dir);

// Replay events for clicking a recorded control and reaching the controls pane's foot.
namespace replay {

// Move to the centre of recorded rectangle `rect` and click the left button there.
nlohmann::json click_on(const nlohmann::json& state, const std::string& rect);
// Wheel steps over the controls pane that bring its foot (the information pane) into view.
void scroll_controls_down(nlohmann::json& events);

}  // namespace replay

}  // namespace vs::testing
