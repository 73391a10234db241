// The Labels pane: the list of labels with their looks, the slicer's label display, and the
// background load that keeps the loaded label map the one the scene names.
#include "ui/labels_pane.h"

#include <cstdio>
#include <filesystem>

#include "core/labels/label_lookup.h"
#include "ui/panes.h"
#include "ui/session/label_edits.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// A choice among an enum's values, in declaration order; true when it changed.
template <class E, std::size_t N>
bool enum_combo(const char* label, E& value, const char* const (&names)[N], const char* tip) {
    int index = int(value);
    const bool changed = ImGui::Combo(label, &index, names, int(N));
    tooltip(tip);
    if (changed && index != int(value)) {
        value = E(index);
        return true;
    }
    return false;
}

}  // namespace

bool LabelsPane::header(EditedScene& st, PaneRects& rects) {
    LabelSettings& labels = st.scene.labels;
    bool changed = false;
    if (st.labels) {
        ImGui::Text("%s: %zu labels", st.labels->map.name().c_str(), st.labels->map.present().size());
    } else if (sync_.loading()) {
        ImGui::Text("Loading %s...", file_name(labels.path).c_str());
    } else {
        ImGui::TextDisabled("%s did not load (see the message line).", file_name(labels.path).c_str());
    }
    if (!labels.path.empty()) tooltip(labels.path.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("Close map")) {
        changed |= set_label_map(st.scene, "");
    }
    record_rect(rects, "labels_close");
    tooltip("Stop showing this label map (labels.path empty); Ctrl+Z brings it back.");

    // Each control goes on the line while there is room, so a narrow pane wraps rather than clips.
    const float field = 6.0f * ImGui::GetFontSize();
    ImGui::SetNextItemWidth(field);
    constexpr const char* kStyles[] = {"outlines", "fills", "hidden"};  // in SlicerLabelStyle order
    static_assert(int(SlicerLabelStyle::outline) == 0 && int(SlicerLabelStyle::off) == 2);
    changed |= enum_combo("slicer", labels.slicer_style, kStyles,
                          "How the slicer draws the labels over the slice: their outlines or translucent fills "
                          "(labels.slicer.style). The selected label is drawn both ways.");
    record_rect(rects, "labels_slicer_style");
    same_line_if_room(field);
    ImGui::SetNextItemWidth(field);
    changed |= slider("##slicer_opacity", labels.slicer_opacity, 0.0, 1.0,
                      "Opacity of the slicer's label outlines or fills (labels.slicer.opacity).", "%.2f");
    record_rect(rects, "labels_slicer_opacity");
    same_line_if_room(ImGui::CalcTextSize("Hide unlabelled").x + 2.0f * ImGui::GetFrameHeight());
    bool hide_unlabelled = labels.unlabelled == UnlabelledDisplay::hide;
    if (checkbox("Hide unlabelled", hide_unlabelled,
                 "Hide the voxels no label claims (label 0) in the render (labels.unlabelled).")) {
        labels.unlabelled = hide_unlabelled ? UnlabelledDisplay::hide : UnlabelledDisplay::show;
        changed = true;
    }
    same_line_if_room(field + ImGui::CalcTextSize("render colour").x);
    ImGui::SetNextItemWidth(field);
    constexpr const char* kModes[] = {"replace", "tint", "off"};  // in LabelColourMode order
    static_assert(int(LabelColourMode::replace) == 0 && int(LabelColourMode::off) == 2);
    changed |= enum_combo("render colour", labels.colour_mode, kModes,
                          "In the render, a label's colour replaces the colour map's, tints it, or is not used "
                          "(labels.colour_mode): then labels only show, hide and scale opacity.");

    filter_.Draw("filter", 10.0f * ImGui::GetFontSize());
    record_rect(rects, "labels_filter");
    tooltip("Show only the labels whose name or number contains this text (comma-separated alternatives, "
            "-text excludes).");
    same_line_if_room(ImGui::CalcTextSize("Show all").x + 2.0f * ImGui::GetStyle().FramePadding.x);
    if (ImGui::SmallButton("Show all") && st.labels) changed |= show_all_labels(st.scene, st.labels->table);
    record_rect(rects, "labels_show_all");
    tooltip("Make every label and the unlabelled voxels visible again (their colours and opacities stay).");
    return changed;
}

bool LabelsPane::list(EditedScene& st, LabelTool& tool, PaneRects& rects) {
    const SceneLabels& loaded = *st.labels;
    const LabelTable shown = apply_label_items(loaded.table, st.scene.labels);
    std::vector<const LabelEntry*> rows;
    for (const LabelEntry& e : shown.entries()) {
        if (e.value == 0) continue;  // the background is labels.unlabelled's, above
        const std::string text = std::to_string(e.value) + " " + e.name;
        if (filter_.PassFilter(text.c_str())) rows.push_back(&e);
    }
    constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                       ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable("##labels", 7, kFlags)) return false;
    ImGui::TableSetupScrollFreeze(0, 1);
    // The controls first and the count last, so a narrow pane clips only the count.
    ImGui::TableSetupColumn("show");
    ImGui::TableSetupColumn("colour");
    ImGui::TableSetupColumn("");
    ImGui::TableSetupColumn("value");
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("opacity", ImGuiTableColumnFlags_WidthFixed, 4.5f * ImGui::GetFontSize());
    ImGui::TableSetupColumn("voxels");
    ImGui::TableHeadersRow();
    bool changed = false;
    ImGuiListClipper clipper;
    clipper.Begin(int(rows.size()));
    int scroll_row = -1;
    if (tool.scroll_to)
        for (int i = 0; i < int(rows.size()); ++i)
            if (rows[std::size_t(i)]->value == tool.selected) scroll_row = i;
    if (scroll_row >= 0) clipper.ForceDisplayRangeByIndices(scroll_row, scroll_row + 1);
    while (clipper.Step()) {
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const LabelEntry& e = *rows[std::size_t(i)];
            const std::string id = std::to_string(e.value);
            ImGui::TableNextRow();
            ImGui::PushID(int(e.value));
            ImGui::TableNextColumn();
            bool visible = e.visible;
            if (ImGui::Checkbox("##visible", &visible))
                changed |= set_label_visible(st.scene, loaded.table, e.value, visible);
            record_rect(rects, ("label_visible_" + id).c_str());
            tooltip("Show or hide this label (labels.items[].visible).");
            ImGui::TableNextColumn();
            float rgb[3] = {e.colour.x, e.colour.y, e.colour.z};
            if (ImGui::ColorEdit3("##colour", rgb, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoLabel))
                changed |= set_label_colour(st.scene, loaded.table, e.value, glm::dvec3(rgb[0], rgb[1], rgb[2]));
            record_rect(rects, ("label_colour_" + id).c_str());
            ImGui::TableNextColumn();
            if (ImGui::SmallButton("only")) changed |= show_only_label(st.scene, loaded.table, e.value);
            record_rect(rects, ("label_only_" + id).c_str());
            tooltip("Show only this label (the unlabelled voxels hide too); Show all brings the others back.");
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(id.c_str());
            ImGui::TableNextColumn();
            if (ImGui::Selectable(e.name.c_str(), tool.selected == int(e.value),
                                  ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowItemOverlap))
                tool.selected = tool.selected == int(e.value) ? -1 : int(e.value);
            record_rect(rects, ("label_row_" + id).c_str());
            if (i == scroll_row) ImGui::SetScrollHereY(0.5f);
            tooltip("Select this label: the information pane shows its statistics and the slicer draws it "
                    "brighter (Ctrl+click a voxel in the slicer selects its label).");
            ImGui::TableNextColumn();
            ImGui::SetNextItemWidth(-FLT_MIN);
            float opacity = e.opacity;
            if (ImGui::SliderFloat("##opacity", &opacity, 0.0f, 1.0f, "%.2f"))
                changed |= set_label_opacity(st.scene, loaded.table, e.value, opacity);
            record_rect(rects, ("label_opacity_" + id).c_str());
            tooltip("Scales the opacity of this label's voxels in the render (labels.items[].opacity).");
            ImGui::TableNextColumn();
            const LabelStatistics* stats = loaded.statistics_of(e.value);
            ImGui::Text("%llu", static_cast<unsigned long long>(stats ? stats->voxels : 0));
            ImGui::PopID();
        }
    }
    tool.scroll_to = false;
    ImGui::EndTable();
    return changed;
}

// What the selected label restricts: the selected seed (matte.seeds[k].label) and the cut
// (cut.keep_labels, cut.remove_labels).
bool LabelsPane::restrictions(Scene& scene, const LabelTool& tool, const SeedTool& seeds, PaneRects& rects) {
    if (tool.selected <= 0) return false;
    const std::uint16_t value = std::uint16_t(tool.selected);
    bool changed = false;
    ImGui::AlignTextToFramePadding();
    ImGui::TextDisabled("label %d:", tool.selected);
    const bool has_seed = seeds.selected >= 0 && seeds.selected < int(scene.matte.seeds.size());
    bool seed_on = has_seed && scene.matte.seeds[std::size_t(seeds.selected)].label == tool.selected;
    same_line_if_room(ImGui::CalcTextSize("selected seed acts on it only").x + ImGui::GetFrameHeight());
    if (!has_seed) ImGui::BeginDisabled();
    if (checkbox("selected seed acts on it only", seed_on,
                 "The selected seed's matte reaches only this label's voxels (matte.seeds[k].label; off: every "
                 "voxel)."))
        changed |= set_seed_label(scene, seeds.selected, value, seed_on);
    if (!has_seed) ImGui::EndDisabled();
    record_rect(rects, "label_seed_only");
    bool keep = contains_label(scene.cut.keep_labels, value);
    same_line_if_room(ImGui::CalcTextSize("never cut").x + ImGui::GetFrameHeight());
    if (checkbox("never cut", keep, "The cut-away leaves this label's voxels (cut.keep_labels)."))
        changed |= set_cut_keeps_label(scene, value, keep);
    record_rect(rects, "label_keep");
    bool cut_only = contains_label(scene.cut.remove_labels, value);
    same_line_if_room(ImGui::CalcTextSize("cut only such").x + ImGui::GetFrameHeight());
    if (checkbox("cut only such", cut_only,
                 "The cut-away removes only the voxels of the labels ticked so (cut.remove_labels; none ticked: "
                 "any label)."))
        changed |= set_cut_removes_label(scene, value, cut_only);
    record_rect(rects, "label_cut_only");
    return changed;
}

bool LabelsPane::draw(EditedScene& st, LabelTool& tool, const SeedTool& seeds, PaneRects& rects) {
    bool changed = header(st, rects);
    if (st.labels) changed |= restrictions(st.scene, tool, seeds, rects);
    if (st.labels) changed |= list(st, tool, rects);
    return changed;
}

bool LabelsPane::draw_browser(EditedScene& st, const std::vector<std::string>& recent, Message& message,
                              PaneRects& rects) {
    const std::string chosen = browser_.draw(recent, rects);
    if (chosen.empty() || !st.volume) return false;
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(chosen, ec);
    message.say("Loading the label map " + file_name(chosen) + "...", false);
    return set_label_map(st.scene, ec ? chosen : absolute.lexically_normal().string());
}

}  // namespace vs::ui
