// Axes projected through the camera basis, far ones first so near ones draw over them.
#include "orientation_marker.h"

#include <algorithm>
#include <array>
#include <string>

#include <glm/geometric.hpp>

#include "core/view/standard_views.h"

namespace vs::ui {

void draw_orientation_marker(ImDrawList* draw, ImVec2 centre, float length, const Camera& cam, bool anatomical) {
    // As 3D Slicer colours them: x (left-right) red, y (anterior-posterior) green, z blue.
    constexpr ImU32 colours[3] = {IM_COL32(230, 80, 80, 255), IM_COL32(90, 210, 90, 255), IM_COL32(100, 140, 255, 255)};
    std::array<int, 3> order{0, 1, 2};
    const auto depth = [&](int a) { return glm::dot(glm::dvec3(a == 0, a == 1, a == 2), cam.forward()); };
    std::sort(order.begin(), order.end(), [&](int a, int b) { return depth(a) > depth(b); });  // farthest first
    draw->AddCircleFilled(centre, length * 1.25f, IM_COL32(0, 0, 0, 90), 32);
    for (const int a : order) {
        const glm::dvec3 axis(a == 0, a == 1, a == 2);
        const ImVec2 tip(centre.x + float(glm::dot(axis, cam.right())) * length,
                         centre.y - float(glm::dot(axis, cam.up())) * length);
        // Axes pointing away from the viewer are drawn fainter.
        const ImU32 c = depth(a) > 0.3 ? (colours[a] & 0x00FFFFFF) | 0x90000000 : colours[a];
        draw->AddLine(centre, tip, c, 2.5f);
        const std::string label = anatomical ? direction_label(axis, true) : std::string(1, char('x' + a));
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        const ImVec2 out(tip.x + (tip.x - centre.x) * 0.25f - 0.5f * size.x, tip.y + (tip.y - centre.y) * 0.25f - 0.5f * size.y);
        draw->AddText(out, c, label.c_str());
    }
}

}  // namespace vs::ui
