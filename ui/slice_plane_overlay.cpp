// Plane-box intersection and its projection into the render view.
#include "slice_plane_overlay.h"

#include "core/view/camera.h"
#include "ui/session/plane_box.h"

namespace vs::ui {

void draw_slice_plane(ImDrawList* draw, const Scene& scene, const Volume& volume, const SlicePlane& plane, ImVec2 min,
                      ImVec2 size) {
    // The data box is axis-aligned in grid space, so the plane meets it there; the corners then
    // go back to world space, where the camera is.
    const PhysicalSpace& space = volume.physical_space();
    SlicePlane grid_plane = plane;
    grid_plane.centre = space.grid_from_world(plane.centre);
    grid_plane.normal = space.grid_direction(plane.normal);
    grid_plane.u = space.grid_direction(plane.u);
    grid_plane.v = space.grid_direction(plane.v);
    std::vector<glm::dvec3> polygon = plane_box_polygon(grid_plane, data_box(volume));
    if (polygon.empty()) return;
    for (glm::dvec3& p : polygon) p = space.world_from_grid(p);
    const Camera cam = world_camera(scene.camera, scene.image.width, scene.image.height, volume);
    const float k = size.y / float(scene.image.height);
    std::vector<ImVec2> screen;
    for (const glm::dvec3& p : polygon) {
        double x = 0.0, y = 0.0;
        if (!cam.project(p, x, y)) return;  // behind a perspective eye: draw nothing rather than garbage
        screen.emplace_back(min.x + float(x + 0.5) * k, min.y + float(y + 0.5) * k);
    }
    draw->PushClipRect(min, ImVec2(min.x + size.x, min.y + size.y), true);
    draw->AddConvexPolyFilled(screen.data(), int(screen.size()), IM_COL32(255, 200, 80, 40));
    draw->AddPolyline(screen.data(), int(screen.size()), IM_COL32(255, 200, 80, 200), ImDrawFlags_Closed, 1.5f);
    draw->PopClipRect();
}

}  // namespace vs::ui
