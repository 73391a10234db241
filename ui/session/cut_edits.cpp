// Cut-away edits: the explorer's default cut, the slicer's normal for the selected seed, and the
// plane a seed cuts with.
#include "cut_edits.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/view/camera.h"

namespace vs::ui {

glm::dvec3 cut_normal_for(const Scene& scene, const SlicePlane& plane) {
    const glm::dvec3 forward = -scene.camera.eye_dir;
    return glm::dot(plane.normal, forward) >= 0.0 ? plane.normal : -plane.normal;
}

bool set_cut_enabled(Scene& scene, bool on) {
    CutSettings& c = scene.cut;
    if (c.enabled == on) return false;
    c.enabled = on;
    bool own_planes = false;
    for (const Seed& s : scene.matte.seeds) own_planes = own_planes || s.cut_normal.has_value();
    if (on && !c.floor && c.facing == CutFacing::normal && !own_planes) {
        c.floor = 0.0;
        c.facing = CutFacing::viewer;
    }
    return true;
}

bool give_slicer_normal(Scene& scene, const SeedTool& tool, const SlicePlane& slicer) {
    if (scene.cut.facing != CutFacing::normal) return false;
    const glm::dvec3 n = cut_normal_for(scene, slicer);
    if (Seed* seed = selected_seed(scene, tool)) {
        if (seed->cut_normal && glm::length(n - *seed->cut_normal) <= 1e-9) return false;
        seed->cut_normal = n;
        return true;
    }
    if (glm::length(n - scene.cut.normal) <= 1e-9) return false;
    scene.cut.normal = n;
    return true;
}

SlicePlane seed_cut_plane(const Scene& scene, const Volume& volume, const Seed& seed) {
    SlicePlane p;
    p.centre = seed.position;
    const glm::dvec3 n = scene.cut.facing == CutFacing::viewer
                             ? world_camera(scene.camera, scene.image.width, scene.image.height, volume).forward()
                             : seed.cut_normal.value_or(scene.cut.normal);
    p.normal = glm::length(n) > 0.0 ? glm::normalize(n) : glm::dvec3(0.0, 1.0, 0.0);
    // Any unit u in the plane, and v completing the basis.
    const glm::dvec3 axis = std::abs(p.normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    p.u = glm::normalize(glm::cross(p.normal, axis));
    p.v = glm::cross(p.normal, p.u);
    return p;
}

}  // namespace vs::ui
