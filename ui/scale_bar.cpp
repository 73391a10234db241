// The scale bar's drawing; its length comes from scale_bar_length (ui/session/view_actions.h).
#include "scale_bar.h"

#include <cstdio>
#include <tuple>

#include "ui/session/view_actions.h"

namespace vs::ui {

void draw_scale_bar(ImDrawList* draw, ImVec2 min, ImVec2 max, double mm_per_pixel) {
    if (!(mm_per_pixel > 0.0)) return;
    const double mm = scale_bar_length(0.25 * (max.x - min.x) * mm_per_pixel);
    if (mm <= 0.0) return;
    const float px = float(mm / mm_per_pixel);
    char label[32];
    std::snprintf(label, sizeof label, mm >= 1.0 ? "%.0f mm" : "%.2g mm", mm);
    const ImVec2 text = ImGui::CalcTextSize(label);
    const float margin = 10.0f;
    const ImVec2 right(max.x - margin, max.y - margin);
    const ImVec2 left(right.x - px, right.y);
    const ImU32 shadow = IM_COL32(0, 0, 0, 160), white = IM_COL32(240, 240, 240, 255);
    for (const auto& [colour, w, d] : {std::tuple{shadow, 4.0f, 1.0f}, std::tuple{white, 2.0f, 0.0f}}) {
        draw->AddLine(ImVec2(left.x + d, left.y + d), ImVec2(right.x + d, right.y + d), colour, w);
        draw->AddLine(ImVec2(left.x + d, left.y - 5 + d), ImVec2(left.x + d, left.y + d), colour, w);
        draw->AddLine(ImVec2(right.x + d, right.y - 5 + d), ImVec2(right.x + d, right.y + d), colour, w);
    }
    const ImVec2 at(right.x - 0.5f * px - 0.5f * text.x, right.y - 6.0f - text.y);
    draw->AddText(ImVec2(at.x + 1, at.y + 1), shadow, label);
    draw->AddText(at, white, label);
}

}  // namespace vs::ui
