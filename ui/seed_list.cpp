// The seed list: select a seed, move it, set its radius, delete it.
#include <cmath>
#include <string>

#include <imgui.h>

#include "ui/panes.h"
#include "ui/widgets.h"

namespace vs::ui {

bool seed_list(ExplorerState& st) {
    auto& seeds = st.scene.matte.seeds;
    if (seeds.empty()) {
        ImGui::TextDisabled("Click in the slicer to plant a seed.");
        return false;
    }
    bool changed = false;
    int remove = -1;
    for (int i = 0; i < int(seeds.size()); ++i) {
        ImGui::PushID(i);
        Seed& s = seeds[i];
        const std::string label = "Seed " + std::to_string(i + 1);
        if (ImGui::Selectable(label.c_str(), st.selected == i, ImGuiSelectableFlags_AllowItemOverlap,
                              ImVec2(ImGui::CalcTextSize("Seed 00").x, 0.0f)))
            st.selected = i;
        tooltip("Select this seed: clicks in the slicer move it, r sets its radius, Delete removes it.");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-2.5f * ImGui::GetFrameHeight());
        changed |= drag3("##pos", s.position, 0.5f, "Seed position (world units); drag to move it.");
        ImGui::SameLine();
        if (ImGui::SmallButton("x")) remove = i;
        tooltip("Delete this seed (Delete deletes the selected one).");
        if (st.selected == i) {
            ImGui::Indent();
            ImGui::SetNextItemWidth(-2.5f * ImGui::GetFrameHeight());
            if (!std::isinf(s.radius)) {
                float r = float(s.radius);
                if (ImGui::DragFloat("radius", &r, 0.25f, 0.0f, 1e6f, "%.1f")) {
                    s.radius = r;
                    st.new_seed_radius = r;
                    changed = true;
                }
                tooltip("The selected seed's radius (world units).");
            } else {
                ImGui::TextDisabled("radius: infinite");
            }
            ImGui::Unindent();
        }
        ImGui::PopID();
    }
    if (remove >= 0) {
        seeds.erase(seeds.begin() + remove);
        if (st.selected >= int(seeds.size())) st.selected = int(seeds.size()) - 1;
        changed = true;
    }
    return changed;
}

}  // namespace vs::ui
