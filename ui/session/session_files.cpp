// Session file rules: ownership, Save As proposals, export paths and the session view file.
#include "session_files.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "config_folder.h"
#include "core/util/atomic_file.h"

namespace vs::ui {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path absolute_in(const std::string& path, const std::string& folder) {
    fs::path p(path);
    if (p.is_relative()) p = fs::path(folder) / p;
    return p.lexically_normal();
}

json vec(glm::dvec3 v) { return {v.x, v.y, v.z}; }
glm::dvec3 vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

}  // namespace

std::string trimmed_path(std::string s) {
    const char* space = " \t\r\n\"'";
    s.erase(0, s.find_first_not_of(space));
    s.erase(s.find_last_not_of(space) + 1);
    return s;
}

bool is_scene_file_path(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".json";
}

bool is_users_own_session(const std::string& path) {
    if (path.empty()) return false;
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec).lexically_normal();
    for (const fs::path& part : abs.parent_path())
        if (part == "assets") return false;
    if (fs::exists(abs, ec)) return ::access(abs.c_str(), W_OK) == 0;
    return true;
}

std::string save_as_proposal(const std::string& path, const std::string& working_folder) {
    const fs::path name = path.empty() ? fs::path("scene.vseeds.json") : fs::path(path).filename();
    fs::path proposal = fs::path(working_folder) / name;
    std::error_code ec;
    const bool same = !path.empty() && fs::equivalent(proposal, path, ec);
    if (same || !is_users_own_session(proposal.string())) {
        std::string stem = name.string();
        const std::size_t dot = stem.find('.');
        const std::string rest = dot == std::string::npos ? ".vseeds.json" : stem.substr(dot);
        stem = stem.substr(0, dot);
        const char* home = std::getenv("HOME");
        const fs::path folder = is_users_own_session((fs::path(working_folder) / "x").string()) || !home
                                    ? fs::path(working_folder) : fs::path(home);
        proposal = folder / (stem + "-mine" + rest);
    }
    return proposal.lexically_normal().string();
}

std::string export_path_for(const std::string& path, const std::string& scene_path, const std::string& working_folder) {
    const std::string folder = scene_path.empty() ? working_folder : absolute_in(scene_path, working_folder).parent_path().string();
    if (!path.empty()) return absolute_in(path, folder).string();
    std::string stem = scene_path.empty() ? "vseeds" : fs::path(scene_path).filename().string();
    stem = stem.substr(0, stem.find('.'));
    return (fs::path(folder) / (stem + ".png")).lexically_normal().string();
}

std::string session_view_path(const std::string& scene_path) {
    fs::path p(scene_path);
    if (p.extension() == ".json") p.replace_extension();
    return p.string() + ".explorer.json";
}

void save_session_view(const std::string& scene_path, const SessionView& view) {
    json j = {{"selected_seed", view.selected}, {"seed_numbers", view.seed_numbers}};
    if (!view.server.empty()) j["server"] = view.server;
    if (view.plane) {
        const SlicePlane& s = *view.plane;
        j["slice_plane"] = {{"centre", vec(s.centre)}, {"normal", vec(s.normal)}, {"u", vec(s.u)}, {"v", vec(s.v)},
                            {"height", s.height}};
    }
    const std::string path = session_view_path(scene_path);
    try {
        write_file_atomically(path, j.dump(2) + '\n');
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

std::optional<SessionView> load_session_view(const std::string& scene_path) {
    const auto text = read_side_file(session_view_path(scene_path));
    if (!text) return std::nullopt;
    const json j = json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return std::nullopt;
    SessionView v;
    try {
        v.selected = j.value("selected_seed", -1);
        if (j.contains("seed_numbers")) v.seed_numbers = j["seed_numbers"].get<std::vector<int>>();
        v.server = j.value("server", std::string());
        if (j.contains("slice_plane")) {
            const json& p = j["slice_plane"];
            SlicePlane s;
            s.centre = vec(p.at("centre"));
            s.normal = vec(p.at("normal"));
            s.u = vec(p.at("u"));
            s.v = vec(p.at("v"));
            s.height = p.at("height").get<double>();
            // Only a sound plane comes back: unit, orthogonal axes and a positive height.
            const bool unit = std::abs(glm::length(s.normal) - 1.0) < 1e-3 && std::abs(glm::length(s.u) - 1.0) < 1e-3;
            if (unit && std::abs(glm::dot(s.u, s.normal)) < 1e-3 && s.height > 0.0) v.plane = orthonormalised(s);
        }
    } catch (const std::exception&) {
        return std::nullopt;
    }
    return v;
}

}  // namespace vs::ui
