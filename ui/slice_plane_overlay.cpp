// Plane-box intersection and its projection into the render view.
#include "slice_plane_overlay.h"

#include "core/view/camera.h"
#include "ui/session/plane_box.h"

namespace vs::ui {

void draw_slice_plane(ImDrawList* draw, const Scene& scene, const SlicePlane& plane, ImVec2 min, ImVec2 size) {
    const Box box = data_box(*scene.volume.data);
    const std::vector<glm::dvec3> polygon = plane_box_polygon(plane, box);
    if (polygon.empty()) return;
    const Camera cam(scene.camera, scene.image.width, scene.image.height, box);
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
