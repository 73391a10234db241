// Pane placement: the splitters' proportions with minimum sizes, recomputed every frame from the window;
// and the record of where things were drawn.
#include <algorithm>
#include <cmath>

#include "ui/panes.h"

namespace vs::ui {

void record_rect(PaneRects& rects, const char* name) {
    record_rect(rects, name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

void record_rect(PaneRects& rects, const char* name, ImVec2 min, ImVec2 max) {
    rects[name] = {min.x, min.y, max.x, max.y};
}

Layout layout_panes(ImVec2 display, float line, const PaneSizes& sizes, bool labels) {
    Layout l;
    const float files_h = 3.0f * line + 6.0f;  // the menu bar, the file fields, the message line
    l.files = {{0, 0}, {display.x, files_h}};
    const float body_h = std::max(display.y - files_h, 1.0f);
    // A fraction, kept between a minimum and what leaves the other side its minimum.
    auto share = [](double fraction, float total, float lo, float other_lo) {
        const float hi = std::max(total - other_lo, 1.0f);
        return std::floor(std::clamp(float(fraction) * total, std::min(lo, hi), hi));
    };
    const float controls_w = share(sizes.controls, display.x, 14.0f * line, 20.0f * line);
    l.controls = {{0, files_h}, {controls_w, body_h}};
    const float right_x = controls_w, right_w = std::max(display.x - controls_w, 1.0f);
    const float maps_h = share(sizes.maps, body_h, 6.0f * line, 8.0f * line);
    const float views_h = std::max(body_h - maps_h, 1.0f);
    const float slicer_w = share(sizes.slicer, right_w, 8.0f * line, 8.0f * line);
    l.slicer = {{right_x, files_h}, {slicer_w, views_h}};
    l.render = {{right_x + slicer_w, files_h}, {right_w - slicer_w, views_h}};
    l.maps = {{right_x, files_h + views_h}, {right_w, maps_h}};
    if (labels) {
        // Two fifths of the strip, at least enough for a label's controls and a short name.
        const float labels_w = share(0.4, right_w, 17.0f * line, 14.0f * line);
        l.maps.size.x = right_w - labels_w;
        l.labels = {{right_x + right_w - labels_w, files_h + views_h}, {labels_w, maps_h}};
    }
    return l;
}

}  // namespace vs::ui
