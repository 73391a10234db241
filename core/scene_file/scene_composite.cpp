// Composite scene fields: format tag, raw layout, map sources and seeds, read and written by hand.
#include "scene_composite.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "core/maps/colour_presets.h"
#include "core/maps/opacity_presets.h"
#include "core/maps/opacity_templates.h"
#include "core/maps/paraview_json.h"
#include "core/scene_file/json_read.h"
#include "core/scene_file/scene_json.h"

namespace vs {
namespace {

using nlohmann::json;

void read_format(const json& x, const std::string& p, Scene&, const std::string&) {
    if (read_string(x, p) != "vseeds-scene") fail_key(p, "must be \"vseeds-scene\"");
}
void read_version(const json& x, const std::string& p, Scene&, const std::string&) {
    if (read_integer(x, p) != 1) fail_key(p, "version " + x.dump() + " is not supported (only 1)");
}
void read_raw(const json& x, const std::string& p, Scene& s, const std::string&) {
    s.volume.raw = x.is_null() ? "" : read_string(x, p);
}

// A map's source is exactly one of its source keys (check_section counts them). A preset's or
// file's colour space applies unless "space", read after the sources, says otherwise.
// An array of fixed-length number arrays, such as [[value, r, g, b], ...], made into items.
template <std::size_t N, class Make>
auto read_rows(const json& x, const std::string& p, const char* row, Make make) {
    if (!x.is_array()) fail_key(p, std::string("must be an array of ") + row);
    std::vector<decltype(make(std::vector<double>{}))> items;
    for (std::size_t i = 0; i < x.size(); ++i)
        items.push_back(make(read_numbers(x[i], p + "[" + std::to_string(i) + "]", N)));
    return items;
}

void read_colour_keys(const json& x, const std::string& p, Scene& s, const std::string&) {
    s.colour_map.source = read_rows<4>(x, p, "[value, r, g, b]", [](const std::vector<double>& n) {
        return ColourKey{n[0], {n[1], n[2], n[3]}};
    });
}
void read_colour_preset(const json& x, const std::string& p, Scene& s, const std::string&) {
    const std::string name = read_string(x, p);
    const ColourPreset* preset = find_colour_preset(name);
    if (!preset) fail_key(p, "\"" + name + "\" is not one of " + colour_preset_names());
    s.colour_map.source = ColourPresetSource{name};
    s.colour_map.space = preset->space;
}
// The file is read now, so a bad file fails the scene load and names itself.
void read_colour_file(const json& x, const std::string& p, Scene& s, const std::string& base_dir) {
    const std::string path = resolve_scene_path(read_string(x, p), base_dir);
    try {
        NamedColourMap m = read_paraview_colour_map(path);
        s.colour_map.source = ColourFileSource{path, std::move(m.keys)};
        s.colour_map.space = m.space;
    } catch (const MapFileError& e) {
        fail_key(p, e.what());
    }
}

void read_opacity_points(const json& x, const std::string& p, Scene& s, const std::string&) {
    s.opacity_map.source = read_rows<2>(x, p, "[value, opacity]", [](const std::vector<double>& n) {
        return OpacityPoint{n[0], n[1]};
    });
}
void read_opacity_preset(const json& x, const std::string& p, Scene& s, const std::string&) {
    const std::string name = read_string(x, p);
    const OpacityPreset* preset = find_opacity_preset(name);
    if (!preset) fail_key(p, "\"" + name + "\" is not one of " + opacity_preset_names());
    s.opacity_map.source = OpacityPresetSource{name};
    s.opacity_map.interpolation = preset->interpolation;
}
void read_opacity_template(const json& x, const std::string& p, Scene& s, const std::string&) {
    const std::string name = read_string(x, p);
    if (!find_opacity_template(name)) fail_key(p, "\"" + name + "\" is not one of " + opacity_template_names());
    s.opacity_map.source = OpacityTemplateSource{name, {}};
}
// Parameters in data units; missing ones default from the value range when the map is evaluated.
void read_opacity_params(const json& x, const std::string& p, Scene& s, const std::string&) {
    auto* source = std::get_if<OpacityTemplateSource>(&s.opacity_map.source);
    const OpacityTemplate* shape = source ? find_opacity_template(source->name) : nullptr;
    if (!shape) fail_key(p, "needs a \"template\"");
    if (!x.is_object()) fail_key(p, "must be an object of numbers");
    source->params.clear();
    for (const auto& item : x.items()) {
        const double v = read_number(item.value(), p + "." + item.key());
        if (auto problem = template_param_problem(*shape, item.key(), v)) fail_key(p + "." + item.key(), *problem);
        source->params[item.key()] = v;
    }
}

// Far more seeds than anyone places by hand, yet a bound: a ray tests every seed, and a sample
// inside many seeds' spheres weighs each of them, so work grows with pixels x seeds.
constexpr std::size_t kMaxSeeds = 1024;

// A seed's own map (null: none), read by the rules of the global map's section into a scratch
// scene; `member` is that section's map in a Scene.
template <class Map>
std::optional<Map> read_seed_map(const json& y, const std::string& path, const char* section, Map Scene::*member,
                                 const std::string& base_dir) {
    if (y.is_null()) return std::nullopt;
    Scene own;
    own.*member = {};
    read_scene_section(y, section, path, own, base_dir);
    return own.*member;
}

// A seed's own map as the scene writer writes the global map's section.
template <class Map>
json seed_map_json(const Map& map, const char* section, Map Scene::*member) {
    Scene own;
    own.*member = map;
    return scene_section_to_json(own, section);
}

void read_seeds(const json& x, const std::string& p, Scene& s, const std::string& base_dir) {
    if (!x.is_array()) fail_key(p, "must be an array of seeds");
    if (x.size() > kMaxSeeds)
        fail_key(p, "holds " + std::to_string(x.size()) + " seeds; at most " + std::to_string(kMaxSeeds) +
                        " are allowed");
    s.matte.seeds.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
        Seed seed;
        ObjectReader sr(x[i], p + "[" + std::to_string(i) + "]");
        sr.with("position", [&](const json& y, const std::string& q) { seed.position = read_vec3(y, q); });
        sr.with("radius", [&](const json& y, const std::string& q) { seed.radius = read_radius(y, q); });
        sr.with("opacity_map", [&](const json& y, const std::string& q) {
            seed.opacity_map = read_seed_map(y, q, "opacity_map", &Scene::opacity_map, base_dir);
        });
        sr.with("colour_map", [&](const json& y, const std::string& q) {
            seed.colour_map = read_seed_map(y, q, "colour_map", &Scene::colour_map, base_dir);
        });
        sr.with("cut_normal", [&](const json& y, const std::string& q) {
            if (!y.is_null()) seed.cut_normal = read_vec3(y, q);
        });
        sr.with("label", [&](const json& y, const std::string& q) { seed.label = read_integer(y, q); });
        s.matte.seeds.push_back(std::move(seed));
    }
}

json vec3_json(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

// A label value: an integer in 0..65535.
std::uint16_t read_label_value(const json& x, const std::string& p) {
    const int v = read_integer(x, p);
    if (v < 0 || v > kMaxLabelValue) fail_key(p, "must be a label value between 0 and 65535, got " + std::to_string(v));
    return std::uint16_t(v);
}

void read_label_items(const json& x, const std::string& p, Scene& s, const std::string&) {
    if (!x.is_array()) fail_key(p, "must be an array of {\"value\": ..., ...}");
    s.labels.items.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::string ip = p + "[" + std::to_string(i) + "]";
        if (!x[i].is_object() || !x[i].contains("value")) fail_key(ip, "must be an object with a \"value\"");
        LabelItem item;
        ObjectReader r(x[i], ip);
        r.with("value", [&](const json& y, const std::string& q) { item.value = read_label_value(y, q); });
        r.with("name", [&](const json& y, const std::string& q) { item.name = read_string(y, q); });
        r.with("colour", [&](const json& y, const std::string& q) { item.colour = read_vec3(y, q); });
        r.with("opacity", [&](const json& y, const std::string& q) { item.opacity = read_number(y, q); });
        r.with("visible", [&](const json& y, const std::string& q) { item.visible = read_boolean(y, q); });
        s.labels.items.push_back(std::move(item));
    }
}

std::optional<json> write_label_items(const Scene& s) {
    json out = json::array();
    for (const LabelItem& item : s.labels.items) {
        json one = {{"value", item.value}};
        if (item.name) one["name"] = *item.name;
        if (item.colour) one["colour"] = vec3_json(*item.colour);
        if (item.opacity) one["opacity"] = *item.opacity;
        if (item.visible) one["visible"] = *item.visible;
        out.push_back(std::move(one));
    }
    return out;
}

std::optional<json> write_seeds(const Scene& s) { return seeds_to_json(s.matte.seeds); }

// A map is saved as its source, so a preset, file or template stays one when reloaded (and a
// preset follows the volume's range rather than freezing the one it was saved with). Each source
// key is written only for its own source.
template <class Source, class F>
auto when_source(F f) {
    return [f](const auto& source) -> std::optional<json> {
        if (const auto* s = std::get_if<Source>(&source)) return f(*s);
        return std::nullopt;
    };
}

std::optional<json> write_colour_keys(const Scene& s) {
    return when_source<ColourKeys>([](const ColourKeys& keys) {
        json out = json::array();
        for (const ColourKey& k : keys) out.push_back({k.value, k.rgb.x, k.rgb.y, k.rgb.z});
        return out;
    })(s.colour_map.source);
}
std::optional<json> write_colour_preset(const Scene& s) {
    return when_source<ColourPresetSource>([](const ColourPresetSource& p) { return json(p.name); })(s.colour_map.source);
}
std::optional<json> write_colour_file(const Scene& s) {
    return when_source<ColourFileSource>([](const ColourFileSource& f) { return json(f.path); })(s.colour_map.source);
}
std::optional<json> write_opacity_points(const Scene& s) {
    return when_source<OpacityPoints>([](const OpacityPoints& points) {
        json out = json::array();
        for (const OpacityPoint& p : points) out.push_back({p.value, p.alpha});
        return out;
    })(s.opacity_map.source);
}
std::optional<json> write_opacity_preset(const Scene& s) {
    return when_source<OpacityPresetSource>([](const OpacityPresetSource& p) { return json(p.name); })(
        s.opacity_map.source);
}
std::optional<json> write_opacity_template(const Scene& s) {
    return when_source<OpacityTemplateSource>([](const OpacityTemplateSource& t) { return json(t.name); })(
        s.opacity_map.source);
}
std::optional<json> write_opacity_params(const Scene& s) {
    return when_source<OpacityTemplateSource>([](const OpacityTemplateSource& t) { return json(t.params); })(
        s.opacity_map.source);
}

const CompositeField kComposites[] = {
    {"format", read_format, [](const Scene&) -> std::optional<json> { return "vseeds-scene"; }},
    {"version", read_version, [](const Scene&) -> std::optional<json> { return 1; }},
    {"volume.raw", read_raw, [](const Scene& s) -> std::optional<json> { return s.volume.raw; }},
    {"colour_map.keys", read_colour_keys, write_colour_keys},
    {"colour_map.preset", read_colour_preset, write_colour_preset},
    {"colour_map.file", read_colour_file, write_colour_file},
    {"opacity_map.points", read_opacity_points, write_opacity_points},
    {"opacity_map.preset", read_opacity_preset, write_opacity_preset},
    {"opacity_map.template", read_opacity_template, write_opacity_template},
    {"opacity_map.params", read_opacity_params, write_opacity_params},
    {"matte.seeds", read_seeds, write_seeds},
    {"labels.items", read_label_items, write_label_items},
};

// A map's source keys, of which a section may hold one; `companion` belongs to source `owner`.
struct OneSource {
    const char* section;
    const char* keys[3];
    const char* message;
    const char* owner = nullptr;
    const char* companion = nullptr;
};
const OneSource kOneSource[] = {
    {"colour_map", {"keys", "preset", "file"}, "give only one of keys, preset or file"},
    {"opacity_map", {"points", "preset", "template"}, "give only one of points, preset or template", "template", "params"},
};

}  // namespace

const CompositeField& composite_field(const std::string& key) {
    for (const CompositeField& c : kComposites)
        if (key == c.key) return c;
    throw std::logic_error("scene field \"" + key + "\" is composite but has no reader");
}

void check_section(const std::string& section, const std::string& path, const json& j) {
    for (const OneSource& rule : kOneSource) {
        if (section != rule.section) continue;
        int sources = 0;
        for (const char* key : rule.keys) sources += j.contains(key) ? 1 : 0;
        if (sources > 1) fail_key(path, rule.message);
    }
}

void drop_other_sources(json& scene_json, const std::string& key) {
    for (const OneSource& rule : kOneSource) {
        const std::string prefix = std::string(rule.section) + ".";
        if (key.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string set = key.substr(prefix.size());
        if (std::find(std::begin(rule.keys), std::end(rule.keys), set) == std::end(rule.keys)) continue;
        auto section = scene_json.find(rule.section);
        if (section == scene_json.end() || !section->is_object()) continue;
        for (const char* other : rule.keys)
            if (set != other) section->erase(other);
        if (rule.companion && set != rule.owner) section->erase(rule.companion);
    }
}

json seeds_to_json(const std::vector<Seed>& seeds) {
    json j = json::array();
    for (const Seed& seed : seeds) {
        json one = {{"position", vec3_json(seed.position)},
                    {"radius", std::isinf(seed.radius) ? json("inf") : json(seed.radius)}};
        if (seed.opacity_map) one["opacity_map"] = seed_map_json(*seed.opacity_map, "opacity_map", &Scene::opacity_map);
        if (seed.colour_map) one["colour_map"] = seed_map_json(*seed.colour_map, "colour_map", &Scene::colour_map);
        if (seed.cut_normal) one["cut_normal"] = vec3_json(*seed.cut_normal);
        if (seed.label != 0) one["label"] = seed.label;
        j.push_back(std::move(one));
    }
    return j;
}

}  // namespace vs
