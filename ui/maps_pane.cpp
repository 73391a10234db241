// The Maps pane: the colour and opacity map makers side by side over the volume's value range.
#include <imgui.h>

#include "ui/panes.h"

namespace vs::ui {

bool MapsPane::draw(Scene& scene, const Volume& v, PaneRects& rects) {
    bool changed = false;
    const ValueFormat format = value_format(v);
    if (ImGui::BeginTable("##maps", 2, ImGuiTableFlags_Resizable | ImGuiTableFlags_BordersInnerV)) {
        ImGui::TableNextColumn();
        ImGui::BeginChild("##colour");
        changed |= colour_.draw(scene.colour_map, v.range(), format, rects);
        ImGui::EndChild();
        record_rect(rects, "colour_map");  // each editor's first row is its bar / plot (tests aim there)
        ImGui::TableNextColumn();
        ImGui::BeginChild("##opacity");
        changed |= opacity_.draw(scene.opacity_map, v.range(), format, v.histogram(256), rects);
        ImGui::EndChild();
        record_rect(rects, "opacity_map");
        ImGui::EndTable();
    }
    return changed;
}

}  // namespace vs::ui
