// Probe text and the render view's cached surface pick.
#include "data_probe.h"

#include <cstdio>


namespace vs::ui {

std::string probe_text(VolumeFactsCache& facts, const Volume& v, UnitsSetting units, const ProbeSample& s) {
    if (!s.inside) return "outside the data";
    const char* unit = facts.of(v, units).units == ValueUnits::hounsfield ? " HU" : "";
    char text[200];
    std::snprintf(text, sizeof text, "%g%s  voxel (%d, %d, %d)  world (%.1f, %.1f, %.1f) mm", double(s.value), unit,
                  s.voxel.x, s.voxel.y, s.voxel.z, s.world.x, s.world.y, s.world.z);
    return text;
}

void draw_probe_label(ImDrawList* draw, ImVec2 min, ImVec2 max, const std::string& text) {
    const float h = ImGui::GetTextLineHeight() + 4.0f;
    draw->AddRectFilled(min, ImVec2(max.x, min.y + h), IM_COL32(0, 0, 0, 150));
    draw->AddText(ImVec2(min.x + 4.0f, min.y + 2.0f), IM_COL32(240, 240, 200, 255), text.c_str());
}

}  // namespace vs::ui
