// The scene file (.vseeds.json): parse with validation, write completely, override keys.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene/scene.h"
#include "core/scene/scene_validation.h"

namespace vs {

// Parses a scene; missing keys take their defaults, unknown keys and wrong types are errors.
// Relative volume paths are resolved against `base_dir` (the scene file's folder).
Scene scene_from_json(const nlohmann::json& j, const std::string& base_dir = "");
nlohmann::json scene_to_json(const Scene& scene);
// The value of the scene key matte.seeds (the explorer's state dump writes its seeds with it).
nlohmann::json seeds_to_json(const std::vector<Seed>& seeds);

Scene load_scene_file(const std::string& path);

// The scene keys as a markdown table (key, type, default, range, what a change redoes, meaning),
// from the field table; README.md's "Scenes" section holds it (tests/scene_file checks).
std::string scene_keys_markdown();
// Writes atomically: a temporary file beside the target, then a rename, so a crash or a full
// disk never leaves a half-written session behind.
void save_scene_file(const Scene& scene, const std::string& path);

// Applies `key.path=JSON` (e.g. `camera.height=200`, `matte.seeds=[...]`) to a scene's JSON.
// A value that is not valid JSON is taken as a string. Setting one source of a map (keys, preset,
// file; points, preset, template) replaces the map's other source. Throws SceneError on a bad path.
void apply_override(nlohmann::json& scene_json, const std::string& assignment);
// Applies each `"key.path": JSON` of the object `set` in order, as apply_override does (a
// sequence step's "set", a remote client's edit). Throws SceneError when `set` is no object.
void apply_overrides(nlohmann::json& scene_json, const nlohmann::json& set);

}  // namespace vs
