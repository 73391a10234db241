// Scene edits behind the explorer's gestures and file actions.
#include "scene_edits.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/maps/map_choice.h"
#include "core/maps/transfer_function.h"
#include "core/view/standard_views.h"

namespace vs::ui {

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

Scene scene_for_new_volume(const Scene& current, const LoadedScene& opened, bool keep_maps, std::string* maps_note) {
    Scene s = current;
    s.volume = opened.scene.volume;
    const Volume& v = *opened.volume;
    s.camera = default_view(v, double(s.image.width) / double(std::max(s.image.height, 1)), current.camera);
    s.matte.seeds.clear();
    s.matte.enabled = false;
    s.cut.enabled = false;
    s.cut.values.reset();
    s.cut.r_cut.reset();
    // The label map was drawn on the old scan; its display choices stay.
    s.labels.path.clear();
    s.labels.table.clear();
    s.labels.items.clear();
    s.cut.keep_labels.clear();
    s.cut.remove_labels.clear();
    if (keep_maps && maps_suit(current, v.range())) {
        if (maps_note) *maps_note = "maps kept";
        return s;
    }
    MapChoice c = choose_maps(v, s.volume.units);
    s.colour_map = std::move(c.colour);
    s.opacity_map = std::move(c.opacity);
    if (maps_note) *maps_note = (keep_maps ? "the current maps do not suit this volume; " : "") + c.why;
    return s;
}

}  // namespace vs::ui
