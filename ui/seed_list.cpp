// The seed list: select a seed, move it, set its radius, delete it (through ui/session/seed_edits.h).
#include <cmath>
#include <string>

#include <imgui.h>

#include "ui/panes.h"
#include "ui/session/seed_edits.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

// The selected seed's radius field; true when it changed.
bool radius_row(Scene& scene, SeedTool& tool, const Seed& s) {
    ImGui::Indent();
    ImGui::SetNextItemWidth(-2.5f * ImGui::GetFrameHeight());
    bool changed = false;
    if (!std::isinf(s.radius)) {
        float r = float(s.radius);
        if (ImGui::DragFloat("radius", &r, 0.25f, 0.0f, 1e6f, "%.1f")) {
            set_radius(scene, tool, r);
            changed = true;
        }
        tooltip("The selected seed's radius (world units).");
    } else {
        ImGui::TextDisabled("radius: infinite");
    }
    ImGui::Unindent();
    return changed;
}

}  // namespace

bool seed_list(Scene& scene, SeedTool& tool, PaneRects& rects) {
    auto& seeds = scene.matte.seeds;
    if (seeds.empty()) {
        ImGui::TextDisabled("Click in the slicer to plant a seed.");
        return false;
    }
    bool changed = false;
    int remove = -1;
    for (int i = 0; i < int(seeds.size()); ++i) {
        ImGui::PushID(i);
        const std::string label = "Seed " + std::to_string(seed_number(scene, tool, i));
        if (ImGui::Selectable(label.c_str(), tool.selected == i, ImGuiSelectableFlags_AllowItemOverlap,
                              ImVec2(ImGui::CalcTextSize("Seed 00").x, 0.0f)))
            select_seed(scene, tool, i);
        record_rect(rects, label.c_str());
        tooltip("Select this seed: drag its cross in the slicer to move it, its circle or r to size it, Delete removes it.");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-2.5f * ImGui::GetFrameHeight());
        glm::dvec3 p = seeds[std::size_t(i)].position;
        if (drag3("##pos", p, 0.5f, "Seed position (world units); drag to move it.")) changed |= move_seed(scene, tool, i, p);
        ImGui::SameLine();
        if (ImGui::SmallButton("x")) remove = i;
        tooltip("Delete this seed (Delete deletes the selected one).");
        if (tool.selected == i) changed |= radius_row(scene, tool, seeds[std::size_t(i)]);
        ImGui::PopID();
    }
    if (remove >= 0) changed |= delete_seed(scene, tool, remove);
    return changed;
}

}  // namespace vs::ui
