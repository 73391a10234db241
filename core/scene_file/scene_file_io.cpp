// Loading and saving scene files.
#include <filesystem>

#include "core/scene_file/scene_json.h"
#include "core/util/atomic_file.h"
#include "core/util/json_depth.h"

namespace vs {

using nlohmann::json;

Scene load_scene_file(const std::string& path) {
    const JsonFile file = read_json_file(path);
    if (file.unreadable) throw SceneError("cannot open scene file \"" + path + "\": it " + file.problem);
    if (!file.value) throw SceneError("scene file \"" + path + "\" " + file.problem);
    return scene_from_json(*file.value, std::filesystem::path(path).parent_path().string());
}

void save_scene_file(const Scene& scene, const std::string& path) {
    try {
        write_file_atomically(path, scene_to_json(scene).dump(2) + "\n");
    } catch (const nlohmann::json::type_error&) {
        // JSON text is UTF-8; a volume or map path with other bytes cannot be written into it.
        throw SceneError("scene file \"" + path + "\" cannot be written: a path in the scene is not valid UTF-8 "
                         "(rename the file to save a scene that names it)");
    } catch (const std::runtime_error& e) {
        throw SceneError("scene file \"" + path + "\" " + e.what());
    }
}

}  // namespace vs
