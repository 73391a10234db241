// Helpers that run the explorer binary under Xvfb and read back what it wrote.
#include "ui_test_helpers.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/view/camera.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"

namespace vs::testing {

using nlohmann::json;

std::string test_folder(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(VSEEDS_UI_TEST_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

void write_small_scene(const std::string& path, double mn, bool corner_seed) {
    Scene s = default_scene();
    s.volume.size = glm::ivec3(96, 96, 48);
    s.image.width = s.image.height = 96;
    s.camera.height.reset();  // frame the smaller phantom
    s.matte.enabled = corner_seed;
    s.matte.mn = mn;
    if (corner_seed) s.matte.seeds = {{{0.0, 0.0, 0.0}, 40.0}};
    save_scene_file(s, path);
}

ExplorerRun run_explorer(const std::string& dir, const std::vector<std::string>& args, const json& events) {
    const std::string state = dir + "/state.json", log = dir + "/stderr.txt";
    std::filesystem::remove(state);
    std::ostringstream cmd;
    cmd << VSEEDS_XVFB_RUN << " -a -s '-screen 0 1600x1000x24' " << VSEEDS_EXPLORER;
    for (const std::string& a : args) cmd << " '" << a << "'";
    cmd << " --size 1100x750 --render-size 96 --timeout 90 --state '" << state << "'";
    if (!events.is_null()) {
        std::ofstream(dir + "/events.json") << events.dump(1);
        cmd << " --replay '" << dir << "/events.json'";
    }
    cmd << " 2> '" << log << "'";
    ExplorerRun run;
    const int status = std::system(cmd.str().c_str());
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(state);
    if (in) run.state = json::parse(in, nullptr, false);
    std::ifstream err(log);
    run.log.assign(std::istreambuf_iterator<char>(err), {});
    return run;
}

json key(const char* k, bool ctrl, bool shift) { return {{"type", "key"}, {"key", k}, {"ctrl", ctrl}, {"shift", shift}}; }

void settle_and_shoot(json& events, const std::string& dir, const std::string& name) {
    events.push_back({{"type", "move"}, {"x", 20}, {"y", 740}, {"shift", false}, {"ctrl", false}});
    events.push_back({{"type", "wait"}, {"frames", 3}});
    events.push_back({{"type", "wait_idle"}});
    events.push_back({{"type", "screenshot"}, {"path", dir + "/" + name + ".png"}});
    events.push_back({{"type", "state"}, {"path", dir + "/" + name + ".json"}});
}

json read_json(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in, nullptr, false);
}

std::array<float, 2> centre_of(const json& state, const std::string& name) {
    const auto r = state.at("rects").at(name).get<std::array<float, 4>>();
    return {0.5f * (r[0] + r[2]), 0.5f * (r[1] + r[3])};
}

Disc seed_on_screen(const json& state, int i) {
    Scene s = scene_from_json(state.at("scene"));
    const VolumePtr volume = load_scene_volume(s);
    const Camera cam = world_camera(s.camera, s.image.width, s.image.height, *volume);
    const Seed& seed = s.matte.seeds.at(std::size_t(i));
    const auto rect = state.at("rects").at("render").get<std::array<float, 4>>();
    const double k = (rect[3] - rect[1]) / s.image.height;  // screen pixels per image pixel
    double x = 0, y = 0;
    cam.project(seed.position, x, y);
    return {rect[0] + (x + 0.5) * k, rect[1] + (y + 0.5) * k, seed.radius / cam.pixel_size_at(seed.position) * k};
}

RegionDiff diff_in_rect(const Image& a, const Image& b, const std::array<float, 4>& rect,
                        const std::vector<Disc>& discs, double tolerance) {
    RegionDiff d;
    d.in_disc.assign(discs.size(), 0);
    for (int y = int(rect[1]); y < int(rect[3]); ++y) {
        for (int x = int(rect[0]); x < int(rect[2]); ++x) {
            const glm::vec3 delta = glm::abs(a.at(x, y) - b.at(x, y));
            if (std::max({delta.x, delta.y, delta.z}) <= tolerance) continue;
            ++d.total;
            std::size_t i = 0;
            auto holds = [&](const Disc& c) {
                const double r = std::hypot(x + 0.5 - c.x, y + 0.5 - c.y);
                return r <= c.r && r >= c.inner;
            };
            while (i < discs.size() && !holds(discs[i])) ++i;
            if (i < discs.size()) ++d.in_disc[i];
            else ++d.outside;
        }
    }
    return d;
}

std::string write_unoriented_nrrd(const std::string& dir) {
    const std::string path = dir + "/top_down.nhdr";
    std::ofstream out(path);
    out << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 16 16 16\nspacings: 1 1 2\nencoding: ascii\n\n";
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i) out << (std::hypot(i - 7.5, j - 7.5, k - 4.0) < 5.0 ? 200 : 0) << ' ';
    return path;
}

namespace replay {

json click_on(const json& state, const std::string& rect) {
    const auto c = centre_of(state, rect);
    return json::array({{{"type", "move"}, {"x", c[0]}, {"y", c[1]}},
                        {{"type", "down"}, {"button", 0}},
                        {{"type", "up"}, {"button", 0}}});
}

void scroll_controls_down(json& events) {
    events.push_back({{"type", "move"}, {"x", 60}, {"y", 300}});
    for (int i = 0; i < 2; ++i) {
        events.push_back({{"type", "wheel"}, {"dy", -30}});
        events.push_back({{"type", "wait"}, {"frames", 3}});
    }
}

}  // namespace replay

}  // namespace vs::testing
