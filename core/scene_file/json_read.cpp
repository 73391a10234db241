// Scene file JSON reading: type checks with messages that name the key.
#include "json_read.h"

#include <cmath>
#include <exception>
#include <filesystem>

namespace vs {

using nlohmann::json;

void fail_key(const std::string& path, const std::string& what) {
    throw SceneError("scene key \"" + path + "\": " + what);
}

ObjectReader::ObjectReader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail_key(path_, "must be an object, got " + std::string(j_.type_name()));
}

ObjectReader::~ObjectReader() noexcept(false) {
    if (std::uncaught_exceptions() > 0) return;
    for (const auto& item : j_.items())
        if (!used_.count(item.key())) throw SceneError("unknown scene key \"" + key_path(item.key()) + "\"");
}

double read_number(const json& v, const std::string& path) {
    if (!v.is_number()) fail_key(path, "must be a number, got " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail_key(path, "must be finite");
    return d;
}

int read_integer(const json& v, const std::string& path) {
    const double d = read_number(v, path);
    if (d != std::floor(d)) fail_key(path, "must be an integer");
    if (std::abs(d) > 2.0e9) fail_key(path, "must be an integer between -2e9 and 2e9");
    return int(d);
}

bool read_boolean(const json& v, const std::string& path) {
    if (!v.is_boolean()) fail_key(path, "must be true or false, got " + std::string(v.type_name()));
    return v.get<bool>();
}

std::string read_string(const json& v, const std::string& path) {
    if (!v.is_string()) fail_key(path, "must be a string, got " + std::string(v.type_name()));
    return v.get<std::string>();
}

std::vector<double> read_numbers(const json& v, const std::string& path, std::size_t count) {
    if (!v.is_array() || v.size() != count)
        fail_key(path, "must be an array of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(read_number(v[i], path + "[" + std::to_string(i) + "]"));
    return out;
}

glm::dvec3 read_vec3(const json& v, const std::string& path) {
    const auto n = read_numbers(v, path, 3);
    return {n[0], n[1], n[2]};
}

double read_radius(const json& v, const std::string& path) {
    if (v.is_string()) {
        if (v.get<std::string>() == "inf") return kInf;
        fail_key(path, "must be a number or \"inf\"");
    }
    return read_number(v, path);
}

std::string resolve_scene_path(const std::string& path, const std::string& base_dir) {
    if (path.empty() || base_dir.empty() || !std::filesystem::path(path).is_relative()) return path;
    return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

}  // namespace vs
