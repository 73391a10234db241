// Range and consistency checks of a scene, shared by the scene file, the CLI and the renderer.
#include "scene_validation.h"

#include <cmath>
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
                } else if constexpr (std::is_same_v<A, Member<std::vector<int>>>) {
                    for (const int v : access.get(s)) check(v);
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

// A direction is normalised where it is used, so its length must be a finite, non-zero double:
// [1e300, 1e300, 0] overflows to an infinite length (and normalises to zero) and [1e-200, 0, 0]
// squares to zero; both are refused on their own key rather than as a fault of another.
void check_direction(const glm::dvec3& v, const std::string& key) {
    const double length = glm::length(v);
    if (v == glm::dvec3(0)) fail(key, "must not be zero");
    if (!std::isfinite(length)) fail(key, "is too long: its length overflows; scale it down (a direction such as [1, 1, 0])");
    if (!(length > 1e-12)) fail(key, "is too short to give a direction; scale it up (a direction such as [1, 1, 0])");
}

// Label items: each value once, colours and opacities in [0, 1].
void check_labels(const LabelSettings& labels) {
    for (std::size_t i = 0; i < labels.items.size(); ++i) {
        const LabelItem& item = labels.items[i];
        const std::string key = "labels.items[" + std::to_string(i) + "]";
        for (std::size_t j = 0; j < i; ++j)
            if (labels.items[j].value == item.value)
                fail("labels.items", "label " + std::to_string(item.value) + " is given twice (items " +
                                         std::to_string(j) + " and " + std::to_string(i) + ")");
        if (item.colour && !(glm::all(glm::greaterThanEqual(*item.colour, glm::dvec3(0))) &&
                             glm::all(glm::lessThanEqual(*item.colour, glm::dvec3(1)))))
            fail(key + ".colour", "must be r, g, b in [0, 1]");
        if (item.opacity && !(*item.opacity >= 0 && *item.opacity <= 1))
            fail(key + ".opacity", "must be in [0, 1], got " + shortest(*item.opacity));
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
    check_direction(c.eye_dir, "camera.eye_dir");
    check_direction(c.up, "camera.up");
    check(glm::length(glm::cross(glm::normalize(c.eye_dir), c.up)) > 1e-9 * glm::length(c.up), "camera.up",
          "must not be zero or parallel to camera.eye_dir");
    check_direction(s.lighting.light_dir, "lighting.light_dir");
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
        if (seed.cut_normal) check_direction(*seed.cut_normal, key + ".cut_normal");
        check(seed.label >= 0 && seed.label <= kMaxLabelValue, key + ".label",
              "must be a label value between 0 and 65535 (0: any), got " + std::to_string(seed.label));
    }
    for (const int kept : s.cut.keep_labels)
        for (const int removed : s.cut.remove_labels)
            check(kept != removed, "cut.keep_labels",
                  "label " + std::to_string(kept) + " is also in cut.remove_labels; a label is either kept or cut");
    check_labels(s.labels);
    check_direction(s.cut.normal, "cut.normal");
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
