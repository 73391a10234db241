// The Maps pane: whose maps it edits (the global ones or a seed's own), then the colour and
// opacity map makers side by side over the volume's value range.
#include <string>
#include <utility>

#include <imgui.h>

#include "ui/panes.h"
#include "ui/session/seed_maps.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

// The selector of whose maps the editors edit: the global maps and every seed with its own.
void target_selector(const Scene& scene, SeedTool& seeds, int target, PaneRects& rects) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Editing");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::CalcTextSize("Seed 000's maps").x + 2.0f * ImGui::GetFrameHeight());
    if (ImGui::BeginCombo("##maps_target", maps_target_label(scene, seeds, target).c_str())) {
        if (ImGui::Selectable(maps_target_label(scene, seeds, -1).c_str(), target < 0)) seeds.maps_seed = -1;
        for (int i = 0; i < int(scene.matte.seeds.size()); ++i)
            if (has_own_maps(scene.matte.seeds[std::size_t(i)]) &&
                ImGui::Selectable(maps_target_label(scene, seeds, i).c_str(), target == i))
                seeds.maps_seed = i;
        ImGui::EndCombo();
    }
    record_rect(rects, "maps_target");
    tooltip(target < 0 ? "The global maps classify the whole volume. A seed with maps of its own (seed list: Own maps) "
                         "can be chosen here."
                       : "This seed's own maps: inside its sphere they blend with the global maps by the matte's "
                         "weight; outside it they do nothing.");
}

}  // namespace

bool MapsPane::draw(Scene& scene, const Volume& v, SeedTool& seeds, PaneRects& rects) {
    const int target = maps_target(scene, seeds);
    if (target != target_) {  // another map: its own selection, drag and file row
        colour_ = ColourMapEditor{"colour"};
        opacity_ = OpacityMapEditor{"opacity"};
        target_ = target;
    }
    target_selector(scene, seeds, target, rects);
    bool changed = false;
    const ValueFormat format = value_format(v);
    // The editors work on copies, so a seed that used a global map gets its own only when edited.
    ColourMapSettings colour = target_colour_map(scene, target);
    OpacityMapSettings opacity = target_opacity_map(scene, target);
    if (ImGui::BeginTable("##maps", 2, ImGuiTableFlags_Resizable | ImGuiTableFlags_BordersInnerV)) {
        ImGui::TableNextColumn();
        ImGui::BeginChild("##colour");
        if (colour_.draw(colour, v.range(), format, rects)) {
            set_target_colour_map(scene, target, std::move(colour));
            changed = true;
        }
        ImGui::EndChild();
        record_rect(rects, "colour_map");  // each editor's first row is its bar / plot (tests aim there)
        ImGui::TableNextColumn();
        ImGui::BeginChild("##opacity");
        if (opacity_.draw(opacity, v.range(), format, v.histogram(256), rects)) {
            set_target_opacity_map(scene, target, std::move(opacity));
            changed = true;
        }
        ImGui::EndChild();
        record_rect(rects, "opacity_map");
        ImGui::EndTable();
    }
    return changed;
}

}  // namespace vs::ui
