// Scene file overrides: `--set key.path=JSON` applied to a scene's JSON.
#include "scene_json.h"

#include "core/scene_file/scene_composite.h"

#include <sstream>
#include <vector>

namespace vs {

using nlohmann::json;

void apply_override(json& j, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw SceneError("override \"" + assignment + "\" must look like key.path=JSON");
    const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    json value = json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;
    json* node = &j;
    std::stringstream parts(path);
    std::string part;
    std::vector<std::string> keys;
    while (std::getline(parts, part, '.')) {
        if (part.empty()) throw SceneError("override \"" + assignment + "\" has an empty key");
        keys.push_back(part);
    }
    drop_other_sources(j, path);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (node->is_null()) *node = json::object();  // a section the scene left to defaults
        if (!node->is_object()) throw SceneError("override \"" + path + "\": \"" + keys[i - 1] + "\" is not an object");
        node = &(*node)[keys[i]];
    }
    *node = value;
}

void apply_overrides(json& j, const json& set) {
    if (!set.is_object()) throw SceneError("\"set\" must be an object of \"key.path\": value");
    for (const auto& item : set.items()) apply_override(j, item.key() + "=" + item.value().dump());
}

}  // namespace vs
