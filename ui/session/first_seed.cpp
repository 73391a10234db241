// The first seed's defaults from the data's scale and the view.
#include "first_seed.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/view/camera.h"

namespace vs::ui {

double view_height(const Scene& scene, const Volume& volume) {
    const CameraSettings c = resolve_camera(scene.camera, world_box(volume));
    if (c.projection == Projection::orthographic) return c.height.value_or(1.0);
    return 2.0 * c.distance.value_or(1.0) * std::tan(glm::radians(c.fov_y_deg) * 0.5);
}

bool apply_first_seed_defaults(Scene& scene, const Volume& volume, SeedTool& tool) {
    if (!scene.matte.seeds.empty()) return false;
    const double diagonal = glm::length(volume.world_extent());
    const double lo = 3.0 * volume.voxel_step(), hi = std::max(0.25 * diagonal, lo);
    tool.new_radius = std::clamp(kFirstSeedViewFraction * view_height(scene, volume), lo, hi);
    scene.matte.mn = kFirstSeedMn;
    scene.matte.mx = kFirstSeedMx;
    scene.matte.enhance_opacity = true;
    return true;
}

}  // namespace vs::ui
