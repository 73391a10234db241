// Show Mapping: the colour map as a gradient bar under the opacity map's curve, drawn with
// the same ColourFunction/OpacityFunction the renderer tabulates.
#include <algorithm>

#include "core/maps/transfer_function.h"
#include "ui/panes.h"

namespace vs::ui {

void draw_map_preview(ImDrawList* draw, ImVec2 min, ImVec2 max, const Scene& scene, const ValueRange& range) {
    const ColourFunction colour(scene.colour_map, range);
    const OpacityFunction opacity(scene.opacity_map, range);
    const float w = max.x - min.x, h = max.y - min.y;
    if (w < 4.0f || h < 8.0f) return;
    draw->AddRectFilled(min, max, IM_COL32(0, 0, 0, 150));
    const float bar_h = std::max(6.0f, h * 0.2f);
    const int steps = std::clamp(int(w / 2.0f), 2, 512);
    auto value_at = [&](int i) { return range.min + double(range.span()) * i / steps; };
    auto col = [](glm::dvec3 c) {
        return ImGui::GetColorU32(ImVec4(float(c.x), float(c.y), float(c.z), 1.0f));
    };
    ImVec2 prev;
    for (int i = 0; i <= steps; ++i) {
        const float x = min.x + w * float(i) / steps;
        const double v = value_at(i);
        if (i < steps) {
            const float x1 = min.x + w * float(i + 1) / steps;
            draw->AddRectFilledMultiColor(ImVec2(x, max.y - bar_h), ImVec2(x1, max.y), col(colour(v)),
                                          col(colour(value_at(i + 1))), col(colour(value_at(i + 1))), col(colour(v)));
        }
        const ImVec2 p(x, max.y - bar_h - 2.0f - float(opacity(v)) * (h - bar_h - 4.0f));
        if (i > 0) draw->AddLine(prev, p, IM_COL32(255, 255, 255, 230), 1.5f);
        prev = p;
    }
    draw->AddRect(min, max, IM_COL32(255, 255, 255, 90));
}

}  // namespace vs::ui
