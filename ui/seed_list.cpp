// The seed list: select a seed, move it, set its radius, delete it (through ui/session/seed_edits.h),
// and give it maps of its own or the global ones back (ui/session/seed_maps.h).
#include <cmath>
#include <string>

#include <imgui.h>

#include "ui/panes.h"
#include "ui/session/seed_edits.h"
#include "ui/session/seed_maps.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

// The selected seed's radius field; true when it changed.
bool radius_row(Scene& scene, SeedTool& tool, const Seed& s) {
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
    return changed;
}

// The selected seed's maps: its own (a focus band around the value under it, editable in the
// Maps panel) or the global ones; true when that changed.
bool maps_row(Scene& scene, const Volume& volume, VoxelSource& voxels, SeedTool& tool, int i, PaneRects& rects) {
    bool changed = false;
    if (has_own_maps(scene.matte.seeds[std::size_t(i)])) {
        if (ImGui::SmallButton("Use global maps")) changed = use_global_maps(scene, i);
        record_rect(rects, "seed_use_global_maps");
        tooltip("Drop this seed's own maps: inside its sphere the global maps show, emphasised by the matte.");
        ImGui::SameLine();
        if (ImGui::SmallButton("Edit maps")) tool.maps_seed = i;
        record_rect(rects, "seed_edit_maps");
        tooltip("Edit this seed's maps in the Maps panel.");
    } else {
        if (ImGui::SmallButton("Own maps")) {
            changed = give_focus_maps(scene, voxels, volume, i);
            tool.maps_seed = i;
        }
        record_rect(rects, "seed_own_maps");
        tooltip("Give this seed maps of its own: an opacity band around the value under it, in a colour of its "
                "own, blended with the global maps inside its sphere.");
    }
    return changed;
}

// A square of the seed's own maps' colour; a click edits them in the Maps panel. A dash when
// the seed uses the global maps.
void swatch(const Scene& scene, const Volume& volume, SeedTool& tool, int i) {
    const float side = ImGui::GetTextLineHeight();
    if (const auto c = seed_swatch(scene, i, volume.range())) {
        const ImVec4 colour(float(c->x), float(c->y), float(c->z), 1.0f);
        if (ImGui::ColorButton("##maps", colour, ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                               ImVec2(side, side)))
            tool.maps_seed = i;
        tooltip("This seed has its own maps (the colour of what it shows); click to edit them in the Maps panel.");
    } else {
        ImGui::Dummy(ImVec2(side, side));
        tooltip("This seed uses the global maps.");
    }
}

}  // namespace

bool seed_list(Scene& scene, const Volume& volume, VoxelSource& voxels, SeedTool& tool, PaneRects& rects) {
    auto& seeds = scene.matte.seeds;
    if (seeds.empty()) {
        ImGui::TextDisabled("Click in the slicer to plant a seed.");
        return false;
    }
    bool changed = false;
    int remove = -1;
    for (int i = 0; i < int(seeds.size()); ++i) {
        ImGui::PushID(i);
        swatch(scene, volume, tool, i);
        ImGui::SameLine();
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
        if (tool.selected == i) {
            ImGui::Indent();
            changed |= radius_row(scene, tool, seeds[std::size_t(i)]);
            changed |= maps_row(scene, volume, voxels, tool, i, rects);
            ImGui::Unindent();
        }
        ImGui::PopID();
    }
    if (remove >= 0) changed |= delete_seed(scene, tool, remove);
    return changed;
}

}  // namespace vs::ui
