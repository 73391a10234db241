// Opening a program's scene from a scene file or a volume, with overrides.
#include "scene_source.h"

#include <filesystem>

#include "core/maps/map_choice.h"
#include "core/scene/scene_validation.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/json_depth.h"

namespace vs {

using nlohmann::json;

json read_json_input(const std::string& path, const char* what) {
    JsonFile file = read_json_file(path);
    if (file.unreadable) throw CliError(std::string("cannot open ") + what + " \"" + path + "\": it " + file.problem);
    if (!file.value) throw CliError(std::string(what) + " \"" + path + "\" " + file.problem);
    return std::move(*file.value);
}

void apply_command_line(const SceneSource& o, Scene& scene) {
    if (!o.volume_path.empty()) scene.volume.path = o.volume_path;
    if (!o.raw.empty()) scene.volume.raw = o.raw;
    if (o.reference) scene.render.reference = true;
}

Scene assemble_scene(const SceneSource& o, json& scene_json, std::string& base_dir) {
    if (o.scene_path.empty()) {
        scene_json = scene_to_json(default_scene());
        // The default scene frames the head phantom (a 330 mm view); another volume is framed
        // by its own box, unless an override says otherwise.
        if (!o.volume_path.empty() || !o.raw.empty()) scene_json["camera"]["height"] = nullptr;
    } else {
        scene_json = read_json_input(o.scene_path, "scene file");
        base_dir = std::filesystem::path(o.scene_path).parent_path().string();
    }
    for (const std::string& s : o.overrides) apply_override(scene_json, s);
    Scene scene = scene_from_json(scene_json, base_dir);
    apply_command_line(o, scene);
    validate_scene(scene);
    return scene;
}

std::vector<SequenceStep> read_sequence_file(const SceneSource& o, const std::string& path, const json& scene_json,
                                             const std::string& base_dir) {
    const json seq = read_json_input(path, "sequence file");
    if (!seq.is_array()) throw CliError("sequence file \"" + path + "\" must be a JSON list of steps");
    return read_sequence_steps(seq, scene_json, base_dir, [&o](Scene& scene) { apply_command_line(o, scene); });
}

bool overrides_key(const SceneSource& o, const std::string& key) {
    for (const std::string& s : o.overrides)
        if (s.compare(0, key.size(), key) == 0 && (s.size() == key.size() || s[key.size()] == '.' || s[key.size()] == '='))
            return true;
    return false;
}

std::string choose_maps_for_command_line_volume(const SceneSource& o, Scene& scene, const VolumeValues& values) {
    if (!o.scene_path.empty() || (o.volume_path.empty() && o.raw.empty())) return "";
    MapChoice c = choose_maps(values, scene.volume.units);
    if (!overrides_key(o, "colour_map")) scene.colour_map = std::move(c.colour);
    if (!overrides_key(o, "opacity_map")) scene.opacity_map = std::move(c.opacity);
    return c.why;
}

}  // namespace vs
