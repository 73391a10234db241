// Reading and writing the slice, probe, pick and volume_facts messages, every field checked.
#include "query_messages.h"

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "core/scene_file/scene_json.h"
#include "core/util/escaped_text.h"
#include "zlib_bytes.h"

namespace vs::server {

using nlohmann::json;

namespace {

json vec_json(glm::dvec3 v) { return {v.x, v.y, v.z}; }

constexpr std::pair<StatedUnits, const char*> kStatedUnits[] = {{StatedUnits::not_stated, "not_stated"},
                                                                {StatedUnits::rescaled, "rescaled"},
                                                                {StatedUnits::hounsfield, "hounsfield"},
                                                                {StatedUnits::other, "other"}};

const char* stated_units_name(StatedUnits u) {
    for (const auto& [value, name] : kStatedUnits)
        if (value == u) return name;
    return "not_stated";
}

StatedUnits parse_stated_units(const std::string& name) {
    for (const auto& [value, n] : kStatedUnits)
        if (name == n) return value;
    throw QueryError("\"calibration.units\" must be not_stated, rescaled, hounsfield or other, not \"" + name + "\"");
}

double number_field(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()))
        throw QueryError(std::string("\"") + key + "\" must be a finite number");
    return j[key].get<double>();
}

glm::dvec3 vec_field(const json& j, const char* key) {
    const json v = j.value(key, json());
    if (!v.is_array() || v.size() != 3) throw QueryError(std::string("\"") + key + "\" must be [x, y, z]");
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
            throw QueryError(std::string("\"") + key + "\" must hold three finite numbers");
        out[i] = v[i].get<double>();
    }
    return out;
}

int side_field(const json& j, const char* key) {
    const double v = number_field(j, key);
    if (v < 1 || v > kMaxSliceSide || v != std::floor(v))
        throw QueryError(std::string("\"") + key + "\" must be a whole number of pixels from 1 to " +
                         std::to_string(kMaxSliceSide));
    return int(v);
}

}  // namespace

json slice_request_json(const SliceRequest& r) {
    return {{"centre", vec_json(r.plane.centre)}, {"normal", vec_json(r.plane.normal)}, {"u", vec_json(r.plane.u)},
            {"v", vec_json(r.plane.v)},           {"plane_height", r.plane.height},      {"width", r.width},
            {"height", r.height}};
}

SliceRequest parse_slice_request(const json& j) {
    SliceRequest r;
    r.plane.centre = vec_field(j, "centre");
    r.plane.normal = vec_field(j, "normal");
    r.plane.u = vec_field(j, "u");
    r.plane.v = vec_field(j, "v");
    r.plane.height = number_field(j, "plane_height");
    if (r.plane.height <= 0.0) throw QueryError("\"plane_height\" must be above 0");
    for (const glm::dvec3* axis : {&r.plane.normal, &r.plane.u, &r.plane.v})
        if (std::abs(glm::length(*axis) - 1.0) > 1e-3)
            throw QueryError("\"normal\", \"u\" and \"v\" must be unit vectors");
    if (std::abs(glm::dot(r.plane.u, r.plane.v)) > 1e-3 || std::abs(glm::dot(r.plane.u, r.plane.normal)) > 1e-3)
        throw QueryError("\"normal\", \"u\" and \"v\" must be at right angles");
    r.width = side_field(j, "width");
    r.height = side_field(j, "height");
    return r;
}

EncodedSlice encode_slice(const SliceImage& s) {
    const std::size_t n = s.value.size();
    std::vector<std::uint8_t> raw(n * sizeof(float) + n);
    std::memcpy(raw.data(), s.value.data(), n * sizeof(float));
    for (std::size_t i = 0; i < n; ++i) raw[n * sizeof(float) + i] = s.inside[i] > 0.5f ? 1 : 0;
    return {{{"width", s.width}, {"height", s.height}, {"compression", "zlib"}, {"raw_bytes", raw.size()}},
            deflate_bytes(raw)};
}

SliceImage decode_slice(const json& h, const std::vector<std::uint8_t>& payload) {
    SliceImage s;
    s.width = side_field(h, "width");
    s.height = side_field(h, "height");
    const std::size_t n = std::size_t(s.width) * std::size_t(s.height);
    if (h.value("compression", "") != "zlib" || h.value("raw_bytes", std::size_t(0)) != n * (sizeof(float) + 1))
        throw QueryError("a slice frame's raw_bytes must be width * height * 5, zlib-compressed");
    const std::vector<std::uint8_t> raw = inflate_bytes(payload, n * (sizeof(float) + 1), "a slice frame");
    s.value.resize(n);
    s.inside.resize(n);
    std::memcpy(s.value.data(), raw.data(), n * sizeof(float));
    for (std::size_t i = 0; i < n; ++i) s.inside[i] = raw[n * sizeof(float) + i] ? 1.0f : 0.0f;
    return s;
}

json probe_request_json(glm::dvec3 world) { return {{"world", vec_json(world)}}; }

glm::dvec3 parse_probe_request(const json& j) { return vec_field(j, "world"); }

json probe_answer_json(const ProbeSample& s) {
    return {{"inside", s.inside},
            {"world", vec_json(s.world)},
            {"voxel", {s.voxel.x, s.voxel.y, s.voxel.z}},
            {"value", s.value}};
}

ProbeSample parse_probe_answer(const json& j) {
    ProbeSample s;
    if (!j.contains("inside") || !j["inside"].is_boolean()) throw QueryError("a probe answer needs \"inside\"");
    s.inside = j["inside"].get<bool>();
    s.world = vec_field(j, "world");
    s.voxel = glm::ivec3(vec_field(j, "voxel"));
    s.value = float(number_field(j, "value"));
    return s;
}

json pick_request_json(const PickRequest& r) {
    json j = {{"x", r.x}, {"y", r.y}, {"surface", r.displayed ? "displayed" : "first"}};
    if (r.displayed) {
        j["fraction"] = r.fraction;
        j["min_alpha"] = r.min_alpha;
    } else {
        j["threshold"] = r.threshold;
    }
    return j;
}

PickRequest parse_pick_request(const json& j) {
    PickRequest r;
    r.x = number_field(j, "x");
    r.y = number_field(j, "y");
    const std::string surface = j.value("surface", "displayed");
    if (surface != "displayed" && surface != "first")
        throw QueryError("\"surface\" must be \"displayed\" or \"first\", not \"" + surface + "\"");
    r.displayed = surface == "displayed";
    auto fraction_field = [&](const char* key, double fallback) {
        if (!j.contains(key)) return fallback;
        const double v = number_field(j, key);
        if (v < 0.0 || v > 1.0) throw QueryError(std::string("\"") + key + "\" must lie in [0, 1]");
        return v;
    };
    r.fraction = fraction_field("fraction", r.fraction);
    r.min_alpha = fraction_field("min_alpha", r.min_alpha);
    r.threshold = fraction_field("threshold", r.threshold);
    return r;
}

json pick_answer_json(const std::optional<glm::dvec3>& p) {
    return p ? json{{"hit", true}, {"point", vec_json(*p)}} : json{{"hit", false}};
}

std::optional<glm::dvec3> parse_pick_answer(const json& j) {
    if (!j.contains("hit") || !j["hit"].is_boolean()) throw QueryError("a pick answer needs \"hit\"");
    if (!j["hit"].get<bool>()) return std::nullopt;
    return vec_field(j, "point");
}

json focus_request_json(const FocusRequest& r) {
    return {{"position", vec_json(r.position)},
            {"radius", std::isfinite(r.radius) && r.radius > 0.0 ? r.radius : 0.0},
            {"seed_index", r.seed_index}};
}

FocusRequest parse_focus_request(const json& j) {
    FocusRequest r;
    r.position = vec_field(j, "position");
    r.radius = number_field(j, "radius");
    const double index = number_field(j, "seed_index");
    if (index < 0 || index > 1e6 || index != std::floor(index)) throw QueryError("\"seed_index\" must be a whole number >= 0");
    r.seed_index = int(index);
    return r;
}

json focus_answer_json(const Scene& scene, const FocusRequest& r, const FocusMaps& maps) {
    Scene holder = scene;
    Seed seed;
    seed.position = r.position;
    seed.radius = r.radius > 0.0 ? r.radius : 1.0;
    seed.opacity_map = maps.opacity;
    seed.colour_map = maps.colour;
    holder.matte.seeds = {seed};
    return {{"seed", seeds_to_json(holder.matte.seeds).at(0)}, {"centre", maps.centre}, {"half_width", maps.half_width}};
}

FocusMaps parse_focus_answer(const json& j, const json& scene_json) {
    if (!j.contains("seed") || !j["seed"].is_object()) throw QueryError("a focus_maps answer needs \"seed\": {...}");
    json holder = scene_json;
    holder["matte"]["seeds"] = json::array({j["seed"]});
    Scene scene;
    try {
        scene = scene_from_json(holder);
    } catch (const std::exception& e) {
        throw QueryError(std::string("a focus_maps answer's seed does not read: ") + e.what());
    }
    const Seed& seed = scene.matte.seeds.at(0);
    if (!seed.opacity_map || !seed.colour_map) throw QueryError("a focus_maps answer's seed has no maps of its own");
    FocusMaps maps;
    maps.opacity = *seed.opacity_map;
    maps.colour = *seed.colour_map;
    maps.centre = j.value("centre", 0.0);
    maps.half_width = j.value("half_width", 0.0);
    return maps;
}

json description_json(const VolumeDescription& d) {
    const glm::dmat3& m = d.space.directions;
    return {{"name", escape_invalid_utf8(d.name)},
            {"dims", {d.dims.x, d.dims.y, d.dims.z}},
            {"spacing", vec_json(d.spacing)},
            {"origin", vec_json(d.space.origin)},
            {"directions", {vec_json(m[0]), vec_json(m[1]), vec_json(m[2])}},
            {"anatomical", d.space.anatomical},
            {"source_type", d.source_type},
            {"modality", escape_invalid_utf8(d.modality)},
            {"frames", d.frames},
            {"range", {d.range.min, d.range.max}},
            {"percentiles", {{"p1", d.p1}, {"p50", d.p50}, {"p99", d.p99}}},
            {"bytes", d.bytes},
            {"units", {{"units", d.units}, {"why", escape_invalid_utf8(d.units_why)}}},
            {"calibration",
             {{"units", stated_units_name(d.calibration.units)}, {"statement", escape_invalid_utf8(d.calibration.statement)}}},
            {"histogram_fine", d.fine_histogram}};
}

VolumeDescription parse_description(const json& j) {
    VolumeDescription d;
    try {
        d.name = j.at("name").get<std::string>();
        d.dims = glm::ivec3(vec_field(j, "dims"));
        d.spacing = vec_field(j, "spacing");
        d.space.origin = vec_field(j, "origin");
        const json& dirs = j.at("directions");
        if (!dirs.is_array() || dirs.size() != 3) throw QueryError("\"directions\" must be three columns");
        for (int c = 0; c < 3; ++c) d.space.directions[c] = vec_field(json{{"column", dirs[c]}}, "column");
        d.space.anatomical = j.at("anatomical").get<bool>();
        d.source_type = j.at("source_type").get<std::string>();
        d.modality = j.at("modality").get<std::string>();
        d.frames = j.at("frames").get<int>();
        d.range = {j.at("range").at(0).get<float>(), j.at("range").at(1).get<float>()};
        d.p1 = number_field(j.at("percentiles"), "p1");
        d.p50 = number_field(j.at("percentiles"), "p50");
        d.p99 = number_field(j.at("percentiles"), "p99");
        d.bytes = j.at("bytes").get<std::uint64_t>();
        d.units = j.at("units").at("units").get<std::string>();
        d.units_why = j.at("units").at("why").get<std::string>();
        d.calibration.units = parse_stated_units(j.at("calibration").at("units").get<std::string>());
        d.calibration.statement = j.at("calibration").at("statement").get<std::string>();
        d.fine_histogram = j.at("histogram_fine").get<std::vector<std::uint64_t>>();
    } catch (const json::exception& e) {
        throw QueryError(std::string("a volume_facts answer is incomplete: ") + e.what());
    }
    return d;
}

}  // namespace vs::server
