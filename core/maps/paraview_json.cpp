// Reading and writing ParaView preset JSON for colour and opacity maps.
#include "paraview_json.h"

#include "core/util/atomic_file.h"
#include "core/util/json_depth.h"

#include <cmath>
#include <filesystem>
#include <fstream>


namespace vs {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& what) {
    throw MapFileError("map file \"" + source + "\": " + what);
}

// The map object: the object itself, or the first of a list.
const json& map_object(const json& j, const std::string& source) {
    if (j.is_array()) {
        if (j.empty()) fail(source, "the list of maps is empty");
        if (!j[0].is_object()) fail(source, "the first entry must be an object, got " + std::string(j[0].type_name()));
        return j[0];
    }
    if (!j.is_object()) fail(source, "must be a map object or a list of them, got " + std::string(j.type_name()));
    return j;
}

std::string name_of(const json& m, const std::string& source) {
    const auto it = m.find("Name");
    if (it == m.end()) return std::filesystem::path(source).stem().string();
    if (!it->is_string()) fail(source, "\"Name\" must be a string");
    return it->get<std::string>();
}

// The flat number list `key`, in groups of `group` with at least one group and x non-decreasing.
std::vector<double> tuples(const json& m, const char* key, std::size_t group, const std::string& source) {
    const auto it = m.find(key);
    if (it == m.end()) fail(source, std::string("has no \"") + key + "\"");
    if (!it->is_array()) fail(source, std::string("\"") + key + "\" must be an array of numbers");
    if (it->empty() || it->size() % group != 0)
        fail(source, std::string("\"") + key + "\" must hold groups of " + std::to_string(group) +
                         " numbers, got " + std::to_string(it->size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& v = (*it)[i];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
            fail(source, std::string("\"") + key + "\"[" + std::to_string(i) + "] must be a finite number");
        out.push_back(v.get<double>());
    }
    for (std::size_t i = group; i < out.size(); i += group)
        if (out[i] < out[i - group])
            fail(source, std::string("\"") + key + "\" positions must not decrease (" +
                             std::to_string(out[i]) + " after " + std::to_string(out[i - group]) + ")");
    return out;
}

void check_unit(double v, const std::string& what, const std::string& source) {
    if (v < 0 || v > 1) fail(source, what + " " + std::to_string(v) + " is outside [0, 1]");
}

void write_atomically(const json& j, const std::string& path) {
    try {
        write_file_atomically(path, j.dump(2) + "\n");
    } catch (const std::runtime_error& e) {
        throw MapFileError("map file \"" + path + "\": " + e.what());
    }
}

json read_json(const std::string& path) {
    JsonFile file = read_json_file(path);
    if (!file.value) fail(path, file.problem);
    return std::move(*file.value);
}

}  // namespace

NamedColourMap parse_paraview_colour_map(const json& j, const std::string& source) {
    const json& m = map_object(j, source);
    NamedColourMap map;
    map.name = name_of(m, source);
    if (const auto it = m.find("ColorSpace"); it != m.end()) {
        const std::string space = it->is_string() ? it->get<std::string>() : "";
        if (space == "RGB")
            map.space = ColourSpace::rgb;
        else if (space == "Lab" || space == "Diverging" || space == "Lab/CIEDE2000")
            map.space = ColourSpace::oklab;
        else
            fail(source, "\"ColorSpace\" " + it->dump() + " is not supported (RGB, Lab, Diverging, Lab/CIEDE2000)");
    }
    const std::vector<double> n = tuples(m, "RGBPoints", 4, source);
    for (std::size_t i = 0; i < n.size(); i += 4) {
        for (int c = 1; c <= 3; ++c) check_unit(n[i + c], "colour component", source);
        map.keys.push_back({n[i], {n[i + 1], n[i + 2], n[i + 3]}});
    }
    return map;
}

NamedColourMap read_paraview_colour_map(const std::string& path) {
    return parse_paraview_colour_map(read_json(path), path);
}

json paraview_colour_map_json(const NamedColourMap& map) {
    json points = json::array();
    for (const ColourKey& k : map.keys) points.insert(points.end(), {k.value, k.rgb.x, k.rgb.y, k.rgb.z});
    return json::array({{{"Name", map.name},
                         {"ColorSpace", map.space == ColourSpace::rgb ? "RGB" : "Lab"},
                         {"RGBPoints", points}}});
}

void write_paraview_colour_map(const NamedColourMap& map, const std::string& path) {
    write_atomically(paraview_colour_map_json(map), path);
}

NamedOpacityMap parse_paraview_opacity_map(const json& j, const std::string& source) {
    const json& m = map_object(j, source);
    NamedOpacityMap map;
    map.name = name_of(m, source);
    if (const auto it = m.find("Interpolation"); it != m.end()) {
        const std::string s = it->is_string() ? it->get<std::string>() : "";
        if (s == "linear")
            map.interpolation = OpacityInterpolation::linear;
        else if (s == "monotone-cubic")
            map.interpolation = OpacityInterpolation::monotone_cubic;
        else
            fail(source, "\"Interpolation\" " + it->dump() + " is not linear or monotone-cubic");
    }
    const std::vector<double> n = tuples(m, "Points", 4, source);
    for (std::size_t i = 0; i < n.size(); i += 4) {
        check_unit(n[i + 1], "opacity", source);
        if (n[i + 2] != 0.5 || n[i + 3] != 0.0)
            fail(source, "point at " + std::to_string(n[i]) +
                             " has midpoint/sharpness other than 0.5/0, which cannot be represented");
        map.points.push_back({n[i], n[i + 1]});
    }
    return map;
}

NamedOpacityMap read_paraview_opacity_map(const std::string& path) {
    return parse_paraview_opacity_map(read_json(path), path);
}

json paraview_opacity_map_json(const NamedOpacityMap& map) {
    json points = json::array();
    for (const OpacityPoint& p : map.points) points.insert(points.end(), {p.value, p.alpha, 0.5, 0.0});
    return json::array({{{"Name", map.name},
                         {"Interpolation", map.interpolation == OpacityInterpolation::linear ? "linear" : "monotone-cubic"},
                         {"Points", points}}});
}

void write_paraview_opacity_map(const NamedOpacityMap& map, const std::string& path) {
    write_atomically(paraview_opacity_map_json(map), path);
}

}  // namespace vs
