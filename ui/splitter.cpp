// The splitter bars and the pane fractions they set.
#include "splitter.h"

namespace vs::ui {

int splitter(const char* id, ImVec2 min, ImVec2 max, bool vertical, float& offset, PaneRects& rects) {
    ImGui::SetNextWindowPos(min);
    ImGui::SetNextWindowSize(ImVec2(max.x - min.x, max.y - min.y));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
    int result = 0;
    if (ImGui::Begin(id, nullptr, flags)) {
        ImGui::InvisibleButton("##bar", ImVec2(max.x - min.x, max.y - min.y));
        record_rect(rects, id);
        const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
        if (hot) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
        if (hot)
            ImGui::GetWindowDrawList()->AddRectFilled(min, max, ImGui::GetColorU32(ImGuiCol_SeparatorHovered));
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        if (ImGui::IsItemActive() && (vertical ? d.x : d.y) != 0.0f) {
            offset += vertical ? d.x : d.y;
            result = 1;
        }
        if (ImGui::IsItemDeactivated() && ImGui::GetIO().MouseDragMaxDistanceSqr[0] > 0.0f) result = 2;
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
    return result;
}

bool pane_splitters(const Layout& l, PaneSizes& sizes, PaneRects& rects) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float half = 4.0f;  // half the bar's thickness
    bool ended = false;
    // Controls | views: the width of the Controls pane.
    float x = l.controls.size.x;
    const float body_top = l.controls.pos.y, body_bottom = l.controls.pos.y + l.controls.size.y;
    int r = splitter("split_controls", ImVec2(x - half, body_top), ImVec2(x + half, body_bottom), true, x, rects);
    if (r == 1) sizes.controls = x / display.x;
    ended |= r == 2;
    // Slicer | render: the slicer's share of the views' width.
    const float right_x = l.slicer.pos.x, right_w = l.slicer.size.x + l.render.size.x;
    float sx = l.render.pos.x;
    r = splitter("split_views", ImVec2(sx - half, l.slicer.pos.y), ImVec2(sx + half, l.slicer.pos.y + l.slicer.size.y),
                 true, sx, rects);
    if (r == 1) sizes.slicer = (sx - right_x) / right_w;
    ended |= r == 2;
    // Views / Maps: the Maps pane's share of the body height.
    float y = l.maps.pos.y;
    r = splitter("split_maps", ImVec2(right_x, y - half), ImVec2(right_x + right_w, y + half), false, y, rects);
    if (r == 1) sizes.maps = (body_bottom - y) / (body_bottom - body_top);
    ended |= r == 2;
    sizes = clamped(sizes);
    return ended;
}

}  // namespace vs::ui
