// Range and consistency checks of a scene, shared by the scene file, the CLI and the renderer.
#include "scene_validation.h"

#include <sstream>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "core/scene/scene_fields.h"
#include "core/volume/physical_space.h"

namespace vs {
namespace {

// 1e-07 rather than std::to_string's 0.000000.
std::string shortest(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw SceneError("scene key \"" + path + "\": " + what);
}

// The ranges of the field table (core/scene/scene_fields.cpp), in its order.
void check_ranges(const Scene& s) {
    for (const SceneField& f : scene_fields()) {
        if (!f.range.limits()) continue;
        auto check = [&](auto value) {
            if (f.range.admits(double(value))) return;
            fail(f.range.reported_as ? f.range.reported_as : f.key,
                 f.range.problem() + (f.range.show_value ? ", got " + shortest(double(value)) : ""));
        };
        std::visit(
            [&](const auto& access) {
                using A = std::decay_t<decltype(access)>;
                if constexpr (std::is_same_v<A, Member<int>> || std::is_same_v<A, Member<double>>)
                    check(access.get(s));
                else if constexpr (std::is_same_v<A, Member<glm::dvec3>>) {
                    for (int c = 0; c < 3; ++c) check(access.get(s)[c]);
                }
                else if constexpr (std::is_same_v<A, Member<std::optional<double>>>) {
                    if (const auto& v = access.get(s)) check(*v);
                } else if constexpr (std::is_same_v<A, Member<std::optional<glm::dvec3>>>) {
                    if (const auto& v = access.get(s))
                        for (int c = 0; c < 3; ++c) check((*v)[c]);
                } else {
                    throw std::logic_error(std::string("scene field ") + f.key + " has a range but is no number");
                }
            },
            f.access);
    }
}

}  // namespace

// Ranges come from the field table; what spans several values or fields is checked here.
void validate_scene(const Scene& s) {
    auto check = [](bool ok, const std::string& key, const std::string& what) {
        if (!ok) fail(key, what);
    };
    check_ranges(s);
    const CameraSettings& c = s.camera;
    check(glm::length(c.eye_dir) > 1e-12, "camera.eye_dir", "must not be zero");
    check(glm::length(glm::cross(glm::normalize(c.eye_dir), c.up)) > 1e-9 * glm::length(c.up), "camera.up",
          "must not be zero or parallel to camera.eye_dir");
    check(glm::length(s.lighting.light_dir) > 1e-12, "lighting.light_dir", "must not be zero");
    // The global maps and each seed's own, under the key that names them.
    auto check_colours = [&](const ColourMapSettings& m, const std::string& key) {
        for (const ColourKey& k : m.keys() ? *m.keys() : ColourKeys{})
            check(glm::all(glm::greaterThanEqual(k.rgb, glm::dvec3(0))) && glm::all(glm::lessThanEqual(k.rgb, glm::dvec3(1))),
                  key + ".keys", "colours must be in [0, 1]");
    };
    auto check_opacities = [&](const OpacityMapSettings& m, const std::string& key) {
        for (const OpacityPoint& p : m.points() ? *m.points() : OpacityPoints{})
            check(p.alpha >= 0 && p.alpha <= 1, key + ".points", "opacities must be in [0, 1]");
    };
    check_colours(s.colour_map, "colour_map");
    check_opacities(s.opacity_map, "opacity_map");
    for (std::size_t i = 0; i < s.matte.seeds.size(); ++i) {
        const Seed& seed = s.matte.seeds[i];
        const std::string key = "matte.seeds[" + std::to_string(i) + "]";
        check(seed.radius >= 0, "matte.seeds", "radius must be >= 0 or \"inf\"");
        if (seed.colour_map) check_colours(*seed.colour_map, key + ".colour_map");
        if (seed.opacity_map) check_opacities(*seed.opacity_map, key + ".opacity_map");
        if (seed.cut_normal) check(glm::length(*seed.cut_normal) > 1e-12, key + ".cut_normal", "must not be zero");
    }
    check(glm::length(s.cut.normal) > 1e-12, "cut.normal", "must not be zero");
    if (!s.volume.orientation.empty()) {
        std::string problem;
        check(directions_from_code(s.volume.orientation, &problem).has_value(), "volume.orientation", problem);
        check(s.volume.orientation.size() == 3, "volume.orientation", "needs three letters, one per grid axis, such as LPI");
    }
    if (s.volume.path.empty()) {
        check(!s.volume.size || (s.volume.size->x >= 1 && s.volume.size->y >= 1 && s.volume.size->z >= 1 &&
                                 double(s.volume.size->x) * s.volume.size->y * s.volume.size->z <= 1024.0 * 1024 * 1024),
              "volume.size", "must be positive with at most 2^30 voxels");
    }
}

}  // namespace vs
