// Reading JSON values of a scene file with errors that name the key and what is wrong.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/scene/scene_fields.h"
#include "core/scene/scene_validation.h"

namespace vs {

// Throws SceneError("scene key "PATH": WHAT").
[[noreturn]] void fail_key(const std::string& path, const std::string& what);

// Reads one JSON object, remembering which keys were used; the destructor reports any key no
// reader asked for (unless an error is already on its way), so no reader can forget the check.
class ObjectReader {
public:
    ObjectReader(const nlohmann::json& j, std::string path);
    ~ObjectReader() noexcept(false);
    ObjectReader(const ObjectReader&) = delete;
    ObjectReader& operator=(const ObjectReader&) = delete;
    // Calls read(value, path) when the key is present.
    template <class F>
    void with(const std::string& key, F read) {
        used_.insert(key);
        auto it = j_.find(key);
        if (it != j_.end()) read(*it, key_path(key));
    }
    std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

private:
    const nlohmann::json& j_;
    std::string path_;
    std::set<std::string> used_;
};

double read_number(const nlohmann::json& v, const std::string& path);
int read_integer(const nlohmann::json& v, const std::string& path);
bool read_boolean(const nlohmann::json& v, const std::string& path);
std::string read_string(const nlohmann::json& v, const std::string& path);
std::vector<double> read_numbers(const nlohmann::json& v, const std::string& path, std::size_t count);
glm::dvec3 read_vec3(const nlohmann::json& v, const std::string& path);
// A number or "inf".
double read_radius(const nlohmann::json& v, const std::string& path);

template <class E>
E read_choice(const nlohmann::json& v, const std::string& path) {
    const std::string s = read_string(v, path);
    std::string known;
    for (const auto& [name, value] : enum_names(E{})) {
        if (s == name) return value;
        known += (known.empty() ? "" : ", ") + std::string(name);
    }
    fail_key(path, "\"" + s + "\" is not one of " + known);
}

// A path as written in a scene, made absolute against the scene file's folder.
std::string resolve_scene_path(const std::string& path, const std::string& base_dir);

}  // namespace vs
