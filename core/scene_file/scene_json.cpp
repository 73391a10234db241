// Scene <-> JSON with strict key and type checking, atomic saving and --set overrides.
#include "scene_json.h"

#include "core/util/atomic_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>


#include "core/maps/colour_presets.h"
#include "core/maps/opacity_presets.h"
#include "core/maps/opacity_templates.h"
#include "core/maps/paraview_json.h"

namespace vs {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw SceneError("scene key \"" + path + "\": " + what);
}

// Reads one JSON object, remembering which keys were used; the destructor reports any key no
// reader asked for (unless an error is already on its way), so no reader can forget the check.
class ObjectReader {
public:
    ObjectReader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
        if (!j_.is_object()) fail(path_, "must be an object, got " + std::string(j_.type_name()));
    }
    ~ObjectReader() noexcept(false) {
        if (std::uncaught_exceptions() > 0) return;
        for (const auto& item : j_.items())
            if (!used_.count(item.key()))
                throw SceneError("unknown scene key \"" + key_path(item.key()) + "\"");
    }
    // Calls read(value, path) when the key is present.
    template <class F>
    void with(const char* key, F read) {
        used_.insert(key);
        auto it = j_.find(key);
        if (it != j_.end()) read(*it, key_path(key));
    }
    std::string key_path(const std::string& key) const {
        return path_.empty() ? key : path_ + "." + key;
    }

private:
    const json& j_;
    std::string path_;
    std::set<std::string> used_;
};

double number(const json& v, const std::string& path) {
    if (!v.is_number()) fail(path, "must be a number, got " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "must be finite");
    return d;
}
int integer(const json& v, const std::string& path) {
    const double d = number(v, path);
    if (d != std::floor(d) || std::abs(d) > 2.0e9) fail(path, "must be an integer");
    return int(d);
}
bool boolean(const json& v, const std::string& path) {
    if (!v.is_boolean()) fail(path, "must be true or false, got " + std::string(v.type_name()));
    return v.get<bool>();
}
std::string string(const json& v, const std::string& path) {
    if (!v.is_string()) fail(path, "must be a string, got " + std::string(v.type_name()));
    return v.get<std::string>();
}
std::vector<double> numbers(const json& v, const std::string& path, std::size_t count) {
    if (!v.is_array() || v.size() != count)
        fail(path, "must be an array of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i)
        out.push_back(number(v[i], path + "[" + std::to_string(i) + "]"));
    return out;
}
glm::dvec3 vec3(const json& v, const std::string& path) {
    const auto n = numbers(v, path, 3);
    return {n[0], n[1], n[2]};
}
template <class E>
E choice(const json& v, const std::string& path, std::initializer_list<std::pair<const char*, E>> options) {
    const std::string s = string(v, path);
    std::string known;
    for (const auto& [name, value] : options) {
        if (s == name) return value;
        known += (known.empty() ? "" : ", ") + std::string(name);
    }
    fail(path, "\"" + s + "\" is not one of " + known);
}
double radius(const json& v, const std::string& path) {
    if (v.is_string()) {
        if (v.get<std::string>() == "inf") return kInf;
        fail(path, "must be a number or \"inf\"");
    }
    return number(v, path);
}
json radius_json(double r) { return std::isinf(r) ? json("inf") : json(r); }
json vec3_json(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

const std::initializer_list<std::pair<const char*, Projection>> kProjections = {
    {"orthographic", Projection::orthographic}, {"perspective", Projection::perspective}};
const std::initializer_list<std::pair<const char*, GradientMethod>> kGradients = {
    {"central", GradientMethod::central}, {"sobel", GradientMethod::sobel}};
const std::initializer_list<std::pair<const char*, ColourSpace>> kSpaces = {
    {"rgb", ColourSpace::rgb}, {"oklab", ColourSpace::oklab}};
const std::initializer_list<std::pair<const char*, OpacityInterpolation>> kInterpolations = {
    {"linear", OpacityInterpolation::linear}, {"monotone-cubic", OpacityInterpolation::monotone_cubic}};

template <class E>
const char* name_of(E value, std::initializer_list<std::pair<const char*, E>> options) {
    for (const auto& [name, v] : options)
        if (v == value) return name;
    return "?";
}

void read_volume(const json& j, VolumeSettings& v, const std::string& base_dir) {
    ObjectReader r(j, "volume");
    r.with("path", [&](const json& x, const std::string& p) {
        v.path = string(x, p);
        if (!v.path.empty() && !base_dir.empty() && std::filesystem::path(v.path).is_relative())
            v.path = (std::filesystem::path(base_dir) / v.path).lexically_normal().string();
    });
    r.with("phantom", [&](const json& x, const std::string& p) { v.phantom = string(x, p); });
    r.with("size", [&](const json& x, const std::string& p) {
        if (x.is_null()) { v.size.reset(); return; }
        if (!x.is_array() || x.size() != 3) fail(p, "must be an array of 3 integers");
        v.size = glm::ivec3(integer(x[0], p + "[0]"), integer(x[1], p + "[1]"), integer(x[2], p + "[2]"));
    });
    r.with("value", [&](const json& x, const std::string& p) { v.value = number(x, p); });
    r.with("raw", [&](const json& x, const std::string& p) { v.raw = x.is_null() ? "" : string(x, p); });
}

void read_camera(const json& j, CameraSettings& c) {
    ObjectReader r(j, "camera");
    r.with("projection", [&](const json& x, const std::string& p) { c.projection = choice(x, p, kProjections); });
    r.with("target", [&](const json& x, const std::string& p) {
        c.target = x.is_null() ? std::nullopt : std::optional(vec3(x, p));
    });
    r.with("eye_dir", [&](const json& x, const std::string& p) { c.eye_dir = vec3(x, p); });
    r.with("up", [&](const json& x, const std::string& p) { c.up = vec3(x, p); });
    r.with("height", [&](const json& x, const std::string& p) {
        c.height = x.is_null() ? std::nullopt : std::optional(number(x, p));
    });
    r.with("fov_y_deg", [&](const json& x, const std::string& p) { c.fov_y_deg = number(x, p); });
    r.with("distance", [&](const json& x, const std::string& p) {
        c.distance = x.is_null() ? std::nullopt : std::optional(number(x, p));
    });
}

void read_lighting(const json& j, LightingSettings& l) {
    ObjectReader r(j, "lighting");
    r.with("ka", [&](const json& x, const std::string& p) { l.ka = number(x, p); });
    r.with("kd", [&](const json& x, const std::string& p) { l.kd = number(x, p); });
    r.with("ks", [&](const json& x, const std::string& p) { l.ks = number(x, p); });
    r.with("m", [&](const json& x, const std::string& p) { l.m = number(x, p); });
    r.with("light_dir", [&](const json& x, const std::string& p) { l.light_dir = vec3(x, p); });
    r.with("two_sided", [&](const json& x, const std::string& p) { l.two_sided = boolean(x, p); });
    r.with("depth_cue", [&](const json& x, const std::string&) {
        ObjectReader d(x, "lighting.depth_cue");
        d.with("enabled", [&](const json& y, const std::string& p) { l.depth_cue = boolean(y, p); });
        d.with("k", [&](const json& y, const std::string& p) { l.k = number(y, p); });
    });
}

// A map is given by exactly one source: explicit keys, a preset, or a ParaView file (read now,
// so a bad file fails the scene load and names itself). A preset's or file's colour space
// applies unless "space" is also given.
void read_colour_map(const json& j, ColourMapSettings& c, const std::string& base_dir) {
    ObjectReader r(j, "colour_map");
    int sources = 0;
    std::optional<ColourSpace> space, source_space;
    r.with("keys", [&](const json& x, const std::string& p) {
        ++sources;
        if (!x.is_array()) fail(p, "must be an array of [value, r, g, b]");
        c.keys.clear();
        for (std::size_t i = 0; i < x.size(); ++i) {
            const auto n = numbers(x[i], p + "[" + std::to_string(i) + "]", 4);
            c.keys.push_back({n[0], {n[1], n[2], n[3]}});
        }
    });
    r.with("preset", [&](const json& x, const std::string& p) {
        ++sources;
        c.preset = string(x, p);
        const ColourPreset* preset = find_colour_preset(c.preset);
        if (!preset) fail(p, "\"" + c.preset + "\" is not one of " + colour_preset_names());
        source_space = preset->space;
    });
    r.with("file", [&](const json& x, const std::string& p) {
        ++sources;
        c.file = string(x, p);
        if (!base_dir.empty() && std::filesystem::path(c.file).is_relative())
            c.file = (std::filesystem::path(base_dir) / c.file).lexically_normal().string();
        try {
            NamedColourMap m = read_paraview_colour_map(c.file);
            c.keys = std::move(m.keys);
            source_space = m.space;
        } catch (const MapFileError& e) {
            fail(p, e.what());
        }
    });
    r.with("space", [&](const json& x, const std::string& p) { space = choice(x, p, kSpaces); });
    if (sources > 1) fail("colour_map", "give only one of keys, preset or file");
    if (space || source_space) c.space = space ? *space : *source_space;
}

// Explicit points, a preset, or a template with parameters (in data units; missing ones
// default from the value range when the map is evaluated).
void read_opacity_map(const json& j, OpacityMapSettings& o) {
    ObjectReader r(j, "opacity_map");
    int sources = 0;
    std::optional<OpacityInterpolation> interpolation, source_interpolation;
    r.with("points", [&](const json& x, const std::string& p) {
        ++sources;
        if (!x.is_array()) fail(p, "must be an array of [value, opacity]");
        o.points.clear();
        for (std::size_t i = 0; i < x.size(); ++i) {
            const auto n = numbers(x[i], p + "[" + std::to_string(i) + "]", 2);
            o.points.push_back({n[0], n[1]});
        }
    });
    r.with("preset", [&](const json& x, const std::string& p) {
        ++sources;
        o.preset = string(x, p);
        const OpacityPreset* preset = find_opacity_preset(o.preset);
        if (!preset) fail(p, "\"" + o.preset + "\" is not one of " + opacity_preset_names());
        source_interpolation = preset->interpolation;
    });
    const OpacityTemplate* shape = nullptr;
    r.with("template", [&](const json& x, const std::string& p) {
        ++sources;
        o.template_name = string(x, p);
        shape = find_opacity_template(o.template_name);
        if (!shape) fail(p, "\"" + o.template_name + "\" is not one of " + opacity_template_names());
    });
    r.with("params", [&](const json& x, const std::string& p) {
        if (!shape) fail(p, "needs a \"template\"");
        if (!x.is_object()) fail(p, "must be an object of numbers");
        o.template_params.clear();
        for (const auto& item : x.items()) {
            const double v = number(item.value(), p + "." + item.key());
            if (auto problem = template_param_problem(*shape, item.key(), v)) fail(p + "." + item.key(), *problem);
            o.template_params[item.key()] = v;
        }
    });
    r.with("interpolation", [&](const json& x, const std::string& p) { interpolation = choice(x, p, kInterpolations); });
    if (sources > 1) fail("opacity_map", "give only one of points, preset or template");
    if (interpolation || source_interpolation) o.interpolation = interpolation ? *interpolation : *source_interpolation;
}

void read_matte(const json& j, MatteSettings& m) {
    ObjectReader r(j, "matte");
    r.with("enabled", [&](const json& x, const std::string& p) { m.enabled = boolean(x, p); });
    r.with("mn", [&](const json& x, const std::string& p) { m.mn = number(x, p); });
    r.with("mx", [&](const json& x, const std::string& p) { m.mx = number(x, p); });
    r.with("enhance_opacity", [&](const json& x, const std::string& p) { m.enhance_opacity = boolean(x, p); });
    r.with("desaturate", [&](const json& x, const std::string& p) { m.desaturate = boolean(x, p); });
    r.with("seeds", [&](const json& x, const std::string& p) {
        if (!x.is_array()) fail(p, "must be an array of seeds");
        m.seeds.clear();
        for (std::size_t i = 0; i < x.size(); ++i) {
            Seed s;
            ObjectReader sr(x[i], p + "[" + std::to_string(i) + "]");
            sr.with("position", [&](const json& y, const std::string& q) { s.position = vec3(y, q); });
            sr.with("radius", [&](const json& y, const std::string& q) { s.radius = radius(y, q); });
            m.seeds.push_back(s);
        }
    });
}

void read_cut(const json& j, CutSettings& c) {
    ObjectReader r(j, "cut");
    r.with("enabled", [&](const json& x, const std::string& p) { c.enabled = boolean(x, p); });
    r.with("normal", [&](const json& x, const std::string& p) { c.normal = vec3(x, p); });
    r.with("r_cut", [&](const json& x, const std::string& p) {
        c.r_cut = x.is_null() ? std::nullopt : std::optional(number(x, p));
    });
    r.with("values", [&](const json& x, const std::string& p) {
        if (x.is_null()) { c.values.reset(); return; }
        const auto n = numbers(x, p, 2);
        c.values = std::array<double, 2>{n[0], n[1]};
    });
}

}  // namespace

Scene scene_from_json(const json& j, const std::string& base_dir) {
    Scene s;
    ObjectReader r(j, "");
    r.with("format", [](const json& x, const std::string& p) {
        if (string(x, p) != "vseeds-scene") fail(p, "must be \"vseeds-scene\"");
    });
    r.with("version", [](const json& x, const std::string& p) {
        if (integer(x, p) != 1) fail(p, "version " + x.dump() + " is not supported (only 1)");
    });
    r.with("volume", [&](const json& x, const std::string&) { read_volume(x, s.volume, base_dir); });
    r.with("image", [&](const json& x, const std::string&) {
        ObjectReader ir(x, "image");
        ir.with("width", [&](const json& y, const std::string& p) { s.image.width = integer(y, p); });
        ir.with("height", [&](const json& y, const std::string& p) { s.image.height = integer(y, p); });
        ir.with("background", [&](const json& y, const std::string& p) { s.image.background = vec3(y, p); });
    });
    r.with("camera", [&](const json& x, const std::string&) { read_camera(x, s.camera); });
    r.with("sampling", [&](const json& x, const std::string&) {
        ObjectReader sr(x, "sampling");
        sr.with("step", [&](const json& y, const std::string& p) { s.sampling.step = number(y, p); });
        sr.with("value_bits", [&](const json& y, const std::string& p) { s.sampling.value_bits = integer(y, p); });
        sr.with("gradient", [&](const json& y, const std::string& p) { s.sampling.gradient = choice(y, p, kGradients); });
    });
    r.with("lighting", [&](const json& x, const std::string&) { read_lighting(x, s.lighting); });
    r.with("colour_map", [&](const json& x, const std::string&) { read_colour_map(x, s.colour_map, base_dir); });
    r.with("opacity_map", [&](const json& x, const std::string&) { read_opacity_map(x, s.opacity_map); });
    r.with("matte", [&](const json& x, const std::string&) { read_matte(x, s.matte); });
    r.with("cut", [&](const json& x, const std::string&) { read_cut(x, s.cut); });
    r.with("render", [&](const json& x, const std::string&) {
        ObjectReader rr(x, "render");
        rr.with("cache", [&](const json& y, const std::string& p) { s.render.cache = boolean(y, p); });
        rr.with("overlay", [&](const json& y, const std::string& p) { s.render.overlay = boolean(y, p); });
        rr.with("progressive", [&](const json& y, const std::string& p) { s.render.progressive = boolean(y, p); });
        rr.with("ert", [&](const json& y, const std::string& p) { s.render.ert = number(y, p); });
        rr.with("cache_budget_mb", [&](const json& y, const std::string& p) { s.render.cache_budget_mb = number(y, p); });
        rr.with("reference", [&](const json& y, const std::string& p) { s.render.reference = boolean(y, p); });
    });
    return s;
}

json scene_to_json(const Scene& s) {
    auto optional_vec3 = [](const std::optional<glm::dvec3>& v) { return v ? vec3_json(*v) : json(nullptr); };
    auto optional_number = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
    json volume = {{"path", s.volume.path}, {"phantom", s.volume.phantom}, {"value", s.volume.value},
                   {"raw", s.volume.raw}};
    volume["size"] = s.volume.size ? json::array({s.volume.size->x, s.volume.size->y, s.volume.size->z}) : json(nullptr);
    json keys = json::array(), points = json::array(), seeds = json::array();
    for (const ColourKey& k : s.colour_map.keys) keys.push_back({k.value, k.rgb.x, k.rgb.y, k.rgb.z});
    for (const OpacityPoint& p : s.opacity_map.points) points.push_back({p.value, p.alpha});
    for (const Seed& seed : s.matte.seeds)
        seeds.push_back({{"position", vec3_json(seed.position)}, {"radius", radius_json(seed.radius)}});
    // A map is saved as its source, so a preset, file or template stays one when reloaded
    // (and a preset follows the volume's range rather than freezing the one it was saved with).
    json colour_map = {{"space", name_of(s.colour_map.space, kSpaces)}};
    if (!s.colour_map.preset.empty()) colour_map["preset"] = s.colour_map.preset;
    else if (!s.colour_map.file.empty()) colour_map["file"] = s.colour_map.file;
    else colour_map["keys"] = keys;
    json opacity_map = {{"interpolation", name_of(s.opacity_map.interpolation, kInterpolations)}};
    if (!s.opacity_map.template_name.empty()) {
        opacity_map["template"] = s.opacity_map.template_name;
        opacity_map["params"] = s.opacity_map.template_params;
    } else if (!s.opacity_map.preset.empty()) {
        opacity_map["preset"] = s.opacity_map.preset;
    } else {
        opacity_map["points"] = points;
    }
    return {
        {"format", "vseeds-scene"},
        {"version", 1},
        {"volume", volume},
        {"image", {{"width", s.image.width}, {"height", s.image.height}, {"background", vec3_json(s.image.background)}}},
        {"camera", {{"projection", name_of(s.camera.projection, kProjections)},
                    {"target", optional_vec3(s.camera.target)},
                    {"eye_dir", vec3_json(s.camera.eye_dir)},
                    {"up", vec3_json(s.camera.up)},
                    {"height", optional_number(s.camera.height)},
                    {"fov_y_deg", s.camera.fov_y_deg},
                    {"distance", optional_number(s.camera.distance)}}},
        {"sampling", {{"step", s.sampling.step}, {"value_bits", s.sampling.value_bits},
                      {"gradient", name_of(s.sampling.gradient, kGradients)}}},
        {"lighting", {{"ka", s.lighting.ka}, {"kd", s.lighting.kd}, {"ks", s.lighting.ks}, {"m", s.lighting.m},
                      {"light_dir", vec3_json(s.lighting.light_dir)}, {"two_sided", s.lighting.two_sided},
                      {"depth_cue", {{"enabled", s.lighting.depth_cue}, {"k", s.lighting.k}}}}},
        {"colour_map", colour_map},
        {"opacity_map", opacity_map},
        {"matte", {{"enabled", s.matte.enabled}, {"mn", s.matte.mn}, {"mx", s.matte.mx},
                   {"enhance_opacity", s.matte.enhance_opacity}, {"desaturate", s.matte.desaturate},
                   {"seeds", seeds}}},
        {"cut", {{"enabled", s.cut.enabled}, {"normal", vec3_json(s.cut.normal)},
                 {"r_cut", optional_number(s.cut.r_cut)},
                 {"values", s.cut.values ? json::array({(*s.cut.values)[0], (*s.cut.values)[1]}) : json(nullptr)}}},
        {"render", {{"cache", s.render.cache}, {"overlay", s.render.overlay},
                    {"progressive", s.render.progressive}, {"ert", s.render.ert},
                    {"cache_budget_mb", s.render.cache_budget_mb}, {"reference", s.render.reference}}},
    };
}

Scene load_scene_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw SceneError("cannot open scene file \"" + path + "\"");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        throw SceneError("scene file \"" + path + "\" is not valid JSON: " + e.what());
    }
    return scene_from_json(j, std::filesystem::path(path).parent_path().string());
}

void save_scene_file(const Scene& scene, const std::string& path) {
    try {
        write_file_atomically(path, scene_to_json(scene).dump(2) + "\n");
    } catch (const std::runtime_error& e) {
        throw SceneError("scene file \"" + path + "\" " + e.what());
    }
}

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
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (node->is_null()) *node = json::object();  // a section the scene left to defaults
        if (!node->is_object()) throw SceneError("override \"" + path + "\": \"" + keys[i - 1] + "\" is not an object");
        node = &(*node)[keys[i]];
    }
    *node = value;
}

}  // namespace vs
