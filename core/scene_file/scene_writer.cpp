// Writing a scene as JSON: every key of the field table (core/scene/scene_fields.h), complete.
#include <algorithm>

#include "core/scene_file/scene_composite.h"
#include "core/scene_file/scene_json.h"

#include "core/scene/scene_fields.h"

namespace vs {
namespace {

using nlohmann::json;

template <class T>
json value_json(const T& v) {
    if constexpr (std::is_same_v<T, glm::dvec3>) return json::array({v.x, v.y, v.z});
    else if constexpr (std::is_same_v<T, glm::ivec3>) return json::array({v.x, v.y, v.z});
    else if constexpr (std::is_same_v<T, std::array<double, 2>>) return json::array({v[0], v[1]});
    else if constexpr (std::is_enum_v<T>) return name_of(v);
    else return json(v);
}
template <class T>
json value_json(const std::optional<T>& v) {
    return v ? value_json(*v) : json(nullptr);
}

std::optional<json> field_json(const SceneField& f, const Scene& s) {
    return std::visit(
        [&](const auto& access) -> std::optional<json> {
            using A = std::decay_t<decltype(access)>;
            if constexpr (std::is_same_v<A, Composite>) return composite_field(f.key).write(s);
            else if constexpr (std::is_same_v<A, PathMember>) return access.get(s);
            else return value_json(access.get(s));
        },
        f.access);
}

}  // namespace

json scene_to_json(const Scene& s) {
    json j = json::object();
    for (const SceneField& f : scene_fields()) {
        std::string pointer = "/" + std::string(f.key);
        std::replace(pointer.begin(), pointer.end(), '.', '/');
        if (auto value = field_json(f, s)) j[json::json_pointer(pointer)] = std::move(*value);
    }
    return j;
}

json scene_section_to_json(const Scene& s, const std::string& section) {
    const std::string prefix = section + ".";
    json j = json::object();
    for (const SceneField& f : scene_fields()) {
        const std::string key = f.key;
        if (key.compare(0, prefix.size(), prefix) != 0) continue;
        std::string pointer = "/" + key.substr(prefix.size());
        std::replace(pointer.begin(), pointer.end(), '.', '/');
        if (auto value = field_json(f, s)) j[json::json_pointer(pointer)] = std::move(*value);
    }
    return j;
}

}  // namespace vs
