// Reading a scene from JSON, section by section as the field table (core/scene/scene_fields.h) lays them out.
#include <iostream>
#include <utility>

#include "core/scene_file/json_read.h"
#include "core/scene_file/scene_composite.h"
#include "core/scene_file/scene_json.h"

namespace vs {
namespace {

using nlohmann::json;

template <class T>
T read_value(const json& x, const std::string& p) {
    if constexpr (std::is_same_v<T, bool>) return read_boolean(x, p);
    else if constexpr (std::is_same_v<T, int>) return read_integer(x, p);
    else if constexpr (std::is_same_v<T, double>) return read_number(x, p);
    else if constexpr (std::is_same_v<T, std::string>) return read_string(x, p);
    else if constexpr (std::is_same_v<T, glm::dvec3>) return read_vec3(x, p);
    else if constexpr (std::is_enum_v<T>) return read_choice<T>(x, p);
    else if constexpr (std::is_same_v<T, std::optional<glm::ivec3>>) {
        if (x.is_null()) return std::nullopt;
        if (!x.is_array() || x.size() != 3) fail_key(p, "must be an array of 3 integers");
        return glm::ivec3(read_integer(x[0], p + "[0]"), read_integer(x[1], p + "[1]"), read_integer(x[2], p + "[2]"));
    } else if constexpr (std::is_same_v<T, std::vector<int>>) {
        if (!x.is_array()) fail_key(p, "must be an array of integers");
        std::vector<int> values;
        for (std::size_t i = 0; i < x.size(); ++i) values.push_back(read_integer(x[i], p + "[" + std::to_string(i) + "]"));
        return values;
    } else if constexpr (std::is_same_v<T, std::optional<std::array<double, 2>>>) {
        if (x.is_null()) return std::nullopt;
        const auto n = read_numbers(x, p, 2);
        return std::array<double, 2>{n[0], n[1]};
    } else {  // std::optional of a plain value: null leaves it to the default
        if (x.is_null()) return std::nullopt;
        return read_value<typename T::value_type>(x, p);
    }
}

void read_field(const SceneField& f, const json& x, const std::string& p, Scene& s, const std::string& base_dir) {
    std::visit(
        [&](const auto& access) {
            using A = std::decay_t<decltype(access)>;
            if constexpr (std::is_same_v<A, Composite>) {
                composite_field(f.key).read(x, p, s, base_dir);
            } else if constexpr (std::is_same_v<A, PathMember>) {
                access.at(s) = resolve_scene_path(read_string(x, p), base_dir);
            } else {
                auto& member = access.at(s);
                member = read_value<std::decay_t<decltype(member)>>(x, p);
            }
        },
        f.access);
}

// Retired keys, with why: accepted and ignored, with a note on stderr, so that scene files that
// set them still load.
constexpr std::pair<const char*, const char*> kRetiredKeys[] = {
    {"sampling.bricks", "on-the-fly gradients read the voxels as stored; there is no bricked copy"}};

// Reads every key of `section` in table order, then its cross-key checks; unknown keys are
// reported by the ObjectReader once all known ones are read.
// `path` names the section in messages: the section itself, or where a seed's map sits.
void read_section(const json& j, const std::string& section, const std::string& path, Scene& s,
                  const std::string& base_dir) {
    ObjectReader r(j, path);
    for (const std::string& child : scene_section_children(section)) {
        const std::string key = section.empty() ? child : section + "." + child;
        r.with(child, [&](const json& x, const std::string& p) {
            if (const SceneField* f = find_scene_field(key)) read_field(*f, x, p, s, base_dir);
            else read_section(x, key, p, s, base_dir);
        });
    }
    for (const auto& [retired, why] : kRetiredKeys) {
        const std::string k = retired;
        const std::size_t dot = k.rfind('.');
        if ((dot == std::string::npos ? std::string() : k.substr(0, dot)) != section) continue;
        r.with(k.substr(dot + 1), [&, why = why](const json&, const std::string& p) {
            std::cerr << "vseeds: note: scene key \"" << p << "\" is retired and ignored (" << why << ")\n";
        });
    }
    check_section(section, path, j);
}

}  // namespace

Scene scene_from_json(const json& j, const std::string& base_dir) {
    Scene s;
    read_section(j, "", "", s, base_dir);
    return s;
}

void read_scene_section(const json& j, const std::string& section, const std::string& path, Scene& scene,
                        const std::string& base_dir) {
    read_section(j, section, path, scene, base_dir);
}

}  // namespace vs
