// Where a program's scene comes from: a scene file or a volume, overrides, the reference mode;
// shared by vseeds-render and vseeds-server so both open a scene alike.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/maps/map_choice.h"
#include "core/scene/scene.h"
#include "core/scene_file/scene_sequence.h"
#include "core/volume/volume.h"

namespace vs {

// Every error a program reports on its command line is one line on stderr.
class CliError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct SceneSource {
    std::string scene_path, volume_path, raw;
    std::vector<std::string> overrides;  // key.path=JSON
    bool reference = false;
};

// Reads a JSON file; a missing or malformed file is a CliError naming `what` and the path.
nlohmann::json read_json_input(const std::string& path, const char* what);

// --volume and --raw stand in for the scene's volume, and --reference asks for the reference
// mode, in the scene and in every sequence step alike.
void apply_command_line(const SceneSource& o, Scene& scene);

// Builds the scene: file (or the default), overrides, command-line volume; then validates it.
// `scene_json` receives the scene's JSON before the command-line volume, `base_dir` the folder
// relative volume paths resolve against.
Scene assemble_scene(const SceneSource& o, nlohmann::json& scene_json, std::string& base_dir);

// The steps of the sequence file `path` over the scene `assemble_scene` built (its `scene_json`
// and `base_dir`), each adjusted by apply_command_line; a missing, malformed or non-list file is
// a CliError naming it, a bad step a SceneError naming the step.
std::vector<SequenceStep> read_sequence_file(const SceneSource& o, const std::string& path,
                                             const nlohmann::json& scene_json, const std::string& base_dir);

// Whether an override sets `key` or a key below it.
bool overrides_key(const SceneSource& o, const std::string& key);

// The default scene's maps are placed for the head phantom's values; a volume given with
// --volume or --raw and no scene file starts with the maps the explorer would choose for it
// (core/maps/map_choice.h), unless an override sets them. Returns why they were chosen, or
// an empty string when the scene keeps its maps.
// `values`: the volume's (volume_values), or a data-parallel run's whole grid's (RenderRanks::values).
std::string choose_maps_for_command_line_volume(const SceneSource& o, Scene& scene, const VolumeValues& values);

}  // namespace vs
