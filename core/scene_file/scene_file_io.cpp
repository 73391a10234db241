// Loading and saving scene files.
#include <filesystem>
#include <fstream>

#include "core/scene_file/scene_json.h"
#include "core/util/atomic_file.h"

namespace vs {

using nlohmann::json;

Scene load_scene_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw SceneError("cannot open scene file \"" + path + "\"");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        throw SceneError("scene file \"" + path + "\" is not valid JSON: " + e.what());
    }
    return scene_from_json(j, std::filesystem::path(path).parent_path().string());
}

void save_scene_file(const Scene& scene, const std::string& path) {
    try {
        write_file_atomically(path, scene_to_json(scene).dump(2) + "\n");
    } catch (const std::runtime_error& e) {
        throw SceneError("scene file \"" + path + "\" " + e.what());
    }
}

}  // namespace vs
