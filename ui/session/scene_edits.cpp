// Scene edits behind the explorer's gestures and file actions.
#include "scene_edits.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/maps/transfer_function.h"

namespace vs::ui {

glm::dvec3 cut_normal_for(const Scene& scene, const SlicePlane& plane) {
    const glm::dvec3 forward = -scene.camera.eye_dir;
    return glm::dot(plane.normal, forward) >= 0.0 ? plane.normal : -plane.normal;
}

void reset_view(Scene& scene, const Scene& initial) {
    scene.camera = initial.camera;
}

void frame_seed(Scene& scene, const Seed& seed) {
    scene.camera.target = seed.position;
    if (!std::isfinite(seed.radius) || seed.radius <= 0.0) return;
    const double height = 3.0 * seed.radius;
    if (scene.camera.projection == Projection::orthographic) scene.camera.height = height;
    else scene.camera.distance = 0.5 * height / std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5);
}

namespace {

// True when the map's interesting values (where opacity is non-zero) fall inside `range`:
// a map made for CT units is kept for another CT volume, not for an 8-bit one.
bool maps_suit(const Scene& s, ValueRange range) {
    const OpacityFunction a(s.opacity_map, range);
    const auto& pts = a.points();
    if (pts.empty()) return true;
    double lo = 1e300, hi = -1e300;
    for (const OpacityPoint& p : pts) {
        if (p.alpha <= 0.0) continue;
        lo = std::min(lo, p.value);
        hi = std::max(hi, p.value);
    }
    if (lo > hi) return false;
    const double span = std::max(double(range.span()), 1e-30);
    return lo >= range.min - 0.05 * span && hi <= range.max + 0.5 * span && (hi - lo) >= 0.05 * span;
}

}  // namespace

Scene scene_for_new_volume(const Scene& current, const VolumeSettings& volume) {
    Scene s = current;
    s.volume = volume;
    s.camera.target.reset();
    s.camera.height.reset();
    s.camera.distance.reset();
    s.matte.seeds.clear();
    s.matte.enabled = false;
    s.cut.enabled = false;
    s.cut.values.reset();
    s.cut.r_cut.reset();
    if (!maps_suit(current, volume.data->range())) {
        s.colour_map = ColourMapSettings{};
        s.colour_map.source = ColourPresetSource{"bone"};
        s.opacity_map = OpacityMapSettings{};
        s.opacity_map.source = OpacityTemplateSource{"ramp", {{"opacity", 0.5}}};
    }
    return s;
}

}  // namespace vs::ui
