// Plane-box intersection (or the disc a seed's cut plane makes in its sphere) projected into the
// render view.
#include "slice_plane_overlay.h"

#include <cmath>
#include <numbers>

#include "core/view/camera.h"
#include "ui/session/cut_edits.h"
#include "ui/session/plane_box.h"

namespace vs::ui {
namespace {

// A convex polygon of world points, outlined in `colour` and faintly filled, over the image.
void draw_world_polygon(ImDrawList* draw, const Scene& scene, const Volume& volume, const std::vector<glm::dvec3>& polygon,
                        ImVec2 min, ImVec2 size, ImU32 colour) {
    if (polygon.size() < 3) return;
    const Camera cam = world_camera(scene.camera, scene.image.width, scene.image.height, volume);
    const float k = size.y / float(scene.image.height);
    std::vector<ImVec2> screen;
    for (const glm::dvec3& p : polygon) {
        double x = 0.0, y = 0.0;
        if (!cam.project(p, x, y)) return;  // behind a perspective eye: draw nothing rather than garbage
        screen.emplace_back(min.x + float(x + 0.5) * k, min.y + float(y + 0.5) * k);
    }
    draw->PushClipRect(min, ImVec2(min.x + size.x, min.y + size.y), true);
    draw->AddConvexPolyFilled(screen.data(), int(screen.size()), (colour & ~IM_COL32_A_MASK) | IM_COL32(0, 0, 0, 40));
    draw->AddPolyline(screen.data(), int(screen.size()), colour, ImDrawFlags_Closed, 1.5f);
    draw->PopClipRect();
}

// Where `plane` (world space) meets the data box, in world space.
std::vector<glm::dvec3> box_polygon(const Volume& volume, const SlicePlane& plane) {
    // The data box is axis-aligned in grid space, so the plane meets it there; the corners then
    // go back to world space, where the camera is.
    const PhysicalSpace& space = volume.physical_space();
    SlicePlane grid_plane = plane;
    grid_plane.centre = space.grid_from_world(plane.centre);
    grid_plane.normal = space.grid_direction(plane.normal);
    grid_plane.u = space.grid_direction(plane.u);
    grid_plane.v = space.grid_direction(plane.v);
    std::vector<glm::dvec3> polygon = plane_box_polygon(grid_plane, data_box(volume));
    for (glm::dvec3& p : polygon) p = space.world_from_grid(p);
    return polygon;
}

}  // namespace

void draw_slice_plane(ImDrawList* draw, const Scene& scene, const Volume& volume, const SlicePlane& plane, ImVec2 min,
                      ImVec2 size, ImU32 colour) {
    draw_world_polygon(draw, scene, volume, box_polygon(volume, plane), min, size, colour);
}

void draw_seed_cut_plane(ImDrawList* draw, const Scene& scene, const Volume& volume, const Seed& seed, ImVec2 min,
                         ImVec2 size) {
    const SlicePlane plane = seed_cut_plane(scene, volume, seed);
    const ImU32 colour = IM_COL32(255, 90, 70, 210);
    if (!std::isfinite(seed.radius)) return draw_slice_plane(draw, scene, volume, plane, min, size, colour);
    // The cut reaches only as far as the seed's sphere: the plane's disc in it.
    constexpr int kSegments = 64;
    std::vector<glm::dvec3> disc;
    for (int i = 0; i < kSegments; ++i) {
        const double t = 2.0 * std::numbers::pi * i / kSegments;
        disc.push_back(plane.centre + seed.radius * (std::cos(t) * plane.u + std::sin(t) * plane.v));
    }
    draw_world_polygon(draw, scene, volume, disc, min, size, colour);
}

}  // namespace vs::ui
