// Histogram bars and the path row used by the colour and opacity map makers.
#include "histogram_plot.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace vs::ui {

void draw_histogram(ImDrawList* draw, ImVec2 min, ImVec2 max, const std::vector<float>& heights, ImU32 colour) {
    if (heights.empty()) return;
    const float w = (max.x - min.x) / float(heights.size());
    for (std::size_t i = 0; i < heights.size(); ++i) {
        const float h = std::clamp(heights[i], 0.0f, 1.0f) * (max.y - min.y);
        if (h <= 0.0f) continue;
        const float x0 = min.x + w * float(i);
        draw->AddRectFilled(ImVec2(x0, max.y - h), ImVec2(x0 + std::max(w, 1.0f), max.y), colour);
    }
}

int path_row(const char* label, std::string& path, const char* first, const char* second) {
    std::array<char, 1024> buffer{};
    std::strncpy(buffer.data(), path.c_str(), buffer.size() - 1);
    const ImGuiStyle& style = ImGui::GetStyle();
    const float buttons = ImGui::CalcTextSize(first).x + ImGui::CalcTextSize(second).x +
                          4 * style.FramePadding.x + 2 * style.ItemSpacing.x;
    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - buttons, 60.0f));
    if (ImGui::InputTextWithHint(label, "map.json", buffer.data(), buffer.size())) path = buffer.data();
    int pressed = 0;
    ImGui::SameLine();
    if (ImGui::Button(first)) pressed = 1;
    ImGui::SameLine();
    if (ImGui::Button(second)) pressed = 2;
    return pressed;
}

}  // namespace vs::ui
