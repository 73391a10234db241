// Pane placement: fixed proportions with minimum sizes, recomputed every frame from the window;
// and the record of where things were drawn.
#include <algorithm>

#include "ui/panes.h"

namespace vs::ui {

void record_rect(ExplorerState& state, const char* name) {
    record_rect(state, name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

void record_rect(ExplorerState& state, const char* name, ImVec2 min, ImVec2 max) {
    state.rects[name] = {min.x, min.y, max.x, max.y};
}

Layout layout_panes(ImVec2 display, float line) {
    Layout l;
    const float files_h = 2.0f * line + 12.0f;
    l.files = {{0, 0}, {display.x, files_h}};
    const float body_h = std::max(display.y - files_h, 1.0f);
    const float controls_w = std::clamp(display.x * 0.24f, std::min(20.0f * line, display.x * 0.4f), 26.0f * line);
    l.controls = {{0, files_h}, {controls_w, body_h}};
    const float right_x = controls_w, right_w = std::max(display.x - controls_w, 1.0f);
    const float maps_h = std::clamp(body_h * 0.3f, std::min(9.0f * line, body_h * 0.45f), 16.0f * line);
    const float views_h = std::max(body_h - maps_h, 1.0f);
    // The render view gets the larger share: it is what the slicer's edits are judged by.
    const float half = std::floor(right_w * 0.46f);
    l.slicer = {{right_x, files_h}, {half, views_h}};
    l.render = {{right_x + half, files_h}, {right_w - half, views_h}};
    l.maps = {{right_x, files_h + views_h}, {right_w, maps_h}};
    return l;
}

}  // namespace vs::ui
