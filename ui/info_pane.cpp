// What the open volume is, read from the volume itself, so the panel stays true after edits.
#include "info_pane.h"

#include <cstdio>
#include <string>

#include <imgui.h>

#include "core/view/standard_views.h"
#include "ui/panes.h"
#include "ui/session/view_actions.h"
#include "ui/session/volume_facts.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

void row(const char* name, const std::string& value) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s", name);
    ImGui::TableNextColumn();
    ImGui::TextWrapped("%s", value.c_str());
}

std::string triple(glm::dvec3 v, const char* format = "%g, %g, %g") {
    char s[128];
    std::snprintf(s, sizeof s, format, v.x, v.y, v.z);
    return s;
}

std::string bytes_text(std::uint64_t b) {
    char s[64];
    std::snprintf(s, sizeof s, "%.1f MB (%llu bytes)", double(b) / (1024.0 * 1024.0), static_cast<unsigned long long>(b));
    return s;
}

}  // namespace

namespace {

bool map_defaults_controls(ExplorerState& st) {
    checkbox("Keep maps", st.keep_maps, "Keep these maps for the next volume opened (when they suit its values); "
             "otherwise each volume opens with maps chosen for its modality and histogram.");
    ImGui::SameLine();
    if (ImGui::SmallButton("Reset maps")) {
        st.say(reset_maps(st), false);
        return true;
    }
    tooltip("Replace the colour and opacity maps by the ones chosen for this volume on open.");
    return false;
}

}  // namespace

bool info_pane(ExplorerState& st) {
    if (!ImGui::CollapsingHeader("Information", ImGuiTreeNodeFlags_DefaultOpen)) return false;
    const Scene& s = st.scene;
    const Volume& v = *s.volume.data;
    const VolumeFacts& f = volume_facts(v);
    const PhysicalSpace& space = v.physical_space();
    if (ImGui::BeginTable("##info", 2, ImGuiTableFlags_SizingStretchProp)) {
        const glm::ivec3 d = v.dims();
        row("name", v.name());
        row("dims", std::to_string(d.x) + " x " + std::to_string(d.y) + " x " + std::to_string(d.z) + " (" +
                        std::to_string(v.voxel_count()) + " voxels)");
        row("type", scalar_type_name(v.source_type()));
        row("spacing", triple(v.spacing()) + " mm");
        row("origin", triple(space.origin) + " mm");
        row("orientation", orientation_code(space) +
                               (space.anatomical ? "" : " (assumed: the file states no patient orientation)"));
        char range[96];
        std::snprintf(range, sizeof range, "%g .. %g", double(v.range().min), double(v.range().max));
        row("range", range);
        char pct[96];
        std::snprintf(pct, sizeof pct, "p1 %g  p50 %g  p99 %g", f.p1, f.p50, f.p99);
        row("percentiles", pct);
        row("units", value_units_name(f.units));
        row("memory", bytes_text(f.bytes));
        if (v.frame_count() > 1)
            row("frames", std::to_string(v.frame_count()) + " along the fourth axis; this is frame " +
                              std::to_string(s.volume.frame));
        row("source", !s.volume.path.empty() ? s.volume.path : !s.volume.phantom.empty() ? "phantom: " + s.volume.phantom : "?");
        row("modality", v.modality().empty() ? "(not in the file)" : v.modality());
        ImGui::EndTable();
    }
    return map_defaults_controls(st);
}

}  // namespace vs::ui
