// ImGui widgets that edit doubles and glm vectors, which ImGui only knows as floats.
#include "widgets.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>

namespace vs::ui {

bool room_on_line(float width) {
    const float line_end = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
    return line_end <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
}

void same_line_if_room(float width) {
    if (room_on_line(width)) ImGui::SameLine();
}

void hint_line(const std::string& lead, std::initializer_list<const char*> hints, bool dim) {
    const float room = ImGui::GetContentRegionAvail().x;
    const float gap = ImGui::CalcTextSize("  ").x, more = ImGui::CalcTextSize("  (more)").x;
    std::string line = lead, all;
    float width = ImGui::CalcTextSize(lead.c_str()).x;
    bool cut = false;
    for (const char* h : hints) {
        all += std::string(all.empty() ? "" : "\n") + h;
        if (cut) continue;
        const float w = gap + ImGui::CalcTextSize(h).x;
        // The last hint needs no room for "(more)" after it.
        const bool last = h == *(hints.end() - 1);
        if (width + w + (last ? 0.0f : more) > room) {
            cut = true;
            continue;
        }
        line += std::string(line.empty() ? "" : "  ") + h;
        width += w;
    }
    if (cut) line += "  (more)";
    if (dim)
        ImGui::TextDisabled("%s", line.c_str());
    else
        ImGui::TextUnformatted(line.c_str());
    if (cut) tooltip(all.c_str());
}

namespace {

// Tooltips wrap at this many font sizes: one long sentence stays a readable block.
constexpr float kTooltipEms = 32.0f;

ImVec2 tooltip_size(const char* text) {
    const ImVec2 t = ImGui::CalcTextSize(text, nullptr, false, kTooltipEms * ImGui::GetFontSize());
    const ImVec2 pad = ImGui::GetStyle().WindowPadding;
    return ImVec2(t.x + 2.0f * pad.x, t.y + 2.0f * pad.y);
}

// The tooltip window at `pos` (its top-left corner), wrapped like tooltip_size measured it.
void tooltip_at(const char* text, ImVec2 pos) {
    ImGui::SetNextWindowPos(pos);
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(kTooltipEms * ImGui::GetFontSize());
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

}  // namespace

void tooltip(const char* text) {
    if (!text || !ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
    // Beside the item: right of it where the window has room, else left of it, else above it,
    // so it never hides the controls under the item (ImGui's own place is under the mouse).
    const ImVec2 size = tooltip_size(text), lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float y = std::clamp(lo.y, 0.0f, std::max(display.y - size.y, 0.0f));
    if (hi.x + gap + size.x <= display.x) return tooltip_at(text, ImVec2(hi.x + gap, y));
    if (lo.x - gap - size.x >= 0.0f) return tooltip_at(text, ImVec2(lo.x - gap - size.x, y));
    tooltip_above(text);
}

void tooltip_above(const char* text) {
    const ImVec2 size = tooltip_size(text), lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float gap = ImGui::GetStyle().ItemSpacing.y;
    const float x = std::clamp(ImGui::GetIO().MousePos.x, 0.0f, std::max(display.x - size.x, 0.0f));
    // Below the item only when there is no room above it (an item at the window's top).
    tooltip_at(text, ImVec2(x, lo.y - gap - size.y >= 0.0f ? lo.y - gap - size.y : hi.y + gap));
}

bool checkbox(const char* label, bool& value, const char* tip) {
    const bool changed = ImGui::Checkbox(label, &value);
    tooltip(tip);
    return changed;
}

bool slider(const char* label, double& value, double lo, double hi, const char* tip, const char* format,
            bool logarithmic) {
    float f = float(value);
    const ImGuiSliderFlags flags = logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
    const bool changed = ImGui::SliderFloat(label, &f, float(lo), float(hi), format, flags) && double(f) != value;
    tooltip(tip);
    if (changed) value = f;
    return changed;
}

bool slider(const char* label, int& value, int lo, int hi, const char* tip) {
    const bool changed = ImGui::SliderInt(label, &value, lo, hi);
    tooltip(tip);
    return changed;
}

bool drag3(const char* label, glm::dvec3& value, float speed, const char* tip) {
    float f[3] = {float(value.x), float(value.y), float(value.z)};
    const bool changed = ImGui::DragFloat3(label, f, speed, 0.0f, 0.0f, "%.1f");
    tooltip(tip);
    if (changed) value = {f[0], f[1], f[2]};
    return changed;
}

bool colour3(const char* label, glm::dvec3& value, const char* tip) {
    float f[3] = {float(value.x), float(value.y), float(value.z)};
    const bool changed = ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Float);
    tooltip(tip);
    if (changed) value = {f[0], f[1], f[2]};
    return changed;
}

bool direction(const char* label, glm::dvec3& dir, const char* tip) {
    const glm::dvec3 d = glm::length(dir) > 0 ? glm::normalize(dir) : glm::dvec3(0, 0, 1);
    // Azimuth about the view's y axis from +z (toward the viewer), elevation toward +y.
    float angles[2] = {float(glm::degrees(std::atan2(d.x, d.z))), float(glm::degrees(std::asin(std::clamp(d.y, -1.0, 1.0))))};
    const bool changed = ImGui::SliderFloat2(label, angles, -180.0f, 180.0f, "%.0f deg");
    tooltip(tip);
    if (changed) {
        const double az = glm::radians(double(angles[0]));
        const double el = glm::radians(std::clamp(double(angles[1]), -90.0, 90.0));
        dir = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
    }
    return changed;
}

}  // namespace vs::ui
