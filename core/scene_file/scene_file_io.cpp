// Loading and saving scene files.
#include <filesystem>

#include "core/scene_file/scene_json.h"
#include "core/util/atomic_file.h"
#include "core/util/json_depth.h"

namespace vs {

using nlohmann::json;

Scene load_scene_file(const std::string& path) {
    const std::optional<std::string> text = read_text_file(path);
    if (!text) throw SceneError("cannot open scene file \"" + path + "\"");
    if (auto problem = json_depth_problem(*text)) throw SceneError("scene file \"" + path + "\" " + *problem);
    json j;
    try {
        j = json::parse(*text);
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
