// What the open volume is, read from the volume itself, so the panel stays true after edits.
#include "info_pane.h"

#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "core/io/loader_support.h"
#include "core/labels/label_lookup.h"
#include "core/util/memory_budget.h"
#include "core/view/standard_views.h"
#include "ui/panes.h"
#include "ui/session/geometry_edits.h"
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

// What rendering keeps resident besides the sample cache, per voxel and in all: the voxels at
// their own width, plus the compact gradient cells when the scene's storage keeps them (the same
// rule the render caches follow), as --info says it.
std::string resident_text(const Volume& v, const VolumeFacts& f, GradientStorage storage) {
    if (!v.holds_voxels()) return "on the render server: none in this process";
    const bool cells = storage == GradientStorage::automatic ? f.auto_keeps_cells : storage == GradientStorage::cells;
    const std::uint64_t cell_bytes = cells ? io::kCellBytesPerVoxel * std::uint64_t(v.voxel_count()) : 0;
    const double per_voxel = double(f.bytes + cell_bytes) / double(v.voxel_count());
    char s[192];
    std::snprintf(s, sizeof s, "%.0f B/voxel, %.1f MB (%s voxels, %s; %s)", per_voxel,
                  double(f.bytes + cell_bytes) / (1024.0 * 1024.0), storage_type_name(v.voxels().type()),
                  f.mapped ? "mapped from the file" : "in memory", cells ? "gradient cells" : "gradients on the fly");
    return s;
}

// The render server's peak resident memory, per rank under mpirun: the volume's boxes, the
// caches and everything else each process holds.
std::string server_memory_text(const LinkStages& stages) {
    const std::vector<std::uint64_t>& peaks = stages.peak_rss_bytes;
    if (peaks.size() == 1) return format_bytes(peaks[0]) + " peak resident";
    std::string text = "peak resident per rank:";
    for (std::size_t r = 0; r < peaks.size(); ++r) text += (r ? ", " : " ") + std::to_string(r) + ": " + format_bytes(peaks[r]);
    return text;
}

// The label map and the selected label: its voxel count, volume and the scan's values inside it.
void label_rows(const SceneLabels& labels, const LabelSettings& settings, const LabelTool& tool, bool hounsfield) {
    row("labels", labels.map.name() + ": " + std::to_string(labels.map.present().size()) + " labels");
    if (tool.selected < 0) {
        row("label", "(none selected: pick one in the Labels pane, or Ctrl+click it in the slicer)");
        return;
    }
    const std::uint16_t value = std::uint16_t(tool.selected);
    const LabelTable shown = apply_label_items(labels.table, settings);
    const LabelEntry* entry = shown.find(value);
    row("label", std::to_string(value) + (entry ? " " + entry->name : ""));
    const LabelStatistics* s = labels.statistics_of(value);
    if (!s) {
        row("voxels", "0 (the map holds no voxel of this label)");
        return;
    }
    char text[160];
    std::snprintf(text, sizeof text, "%llu (%.1f mm^3, %.2f ml)", static_cast<unsigned long long>(s->voxels),
                  s->volume_mm3, s->volume_mm3 / 1000.0);
    row("voxels", text);
    const char* unit = hounsfield ? " HU" : "";
    std::snprintf(text, sizeof text, "mean %.4g%s  min %.4g  max %.4g", s->mean, unit, s->min, s->max);
    row("inside", text);
}

}  // namespace

namespace {

bool map_defaults_controls(EditedScene& st, FileSession& files, Message& message) {
    checkbox("Keep maps", files.keep_maps, "Keep these maps for the next volume opened (when they suit its values); "
             "otherwise each volume opens with maps chosen for its modality and histogram.");
    ImGui::SameLine();
    if (ImGui::SmallButton("Reset maps")) {
        message.say(reset_maps(st), false);
        return true;
    }
    tooltip("Replace the colour and opacity maps by the ones chosen for this volume on open.");
    return false;
}

// A row whose value the user may correct: three numbers, applied on Enter.
bool triple_field_row(const char* name, const char* id, glm::dvec3& value, const char* help) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s", name);
    ImGui::TableNextColumn();
    ImGui::SetNextItemWidth(-FLT_MIN);
    const bool entered = ImGui::InputScalarN(id, ImGuiDataType_Double, &value.x, 3, nullptr, nullptr, "%g",
                                             ImGuiInputTextFlags_EnterReturnsTrue);
    tooltip(help);
    return entered;
}

// The file read again with corrected geometry (the reload keeps maps and carries the seeds).
void request_geometry(FileSession& files, VolumeSettings v, std::string label) {
    files.requested_volume = VolumeRequest{std::move(v), std::move(label)};
}

void orientation_controls(const EditedScene& st, FileSession& files, PaneRects& rects) {
    constexpr const char* kRects[3] = {"flip_lr", "flip_ap", "flip_si"};
    for (int pair = 0; pair < 3; ++pair) {
        if (pair > 0) ImGui::SameLine();
        const bool clicked = ImGui::SmallButton(kFlips[pair].name);
        record_rect(rects, kRects[pair]);
        if (clicked) request_flip(st, files, pair);
        tooltip((std::string(kFlips[pair].help) + " Saved in the session as volume.orientation; Ctrl+Z undoes it.").c_str());
    }
    const VolumeSettings& open = st.scene.volume;
    if (open.spacing || open.origin || !open.orientation.empty()) {
        ImGui::SameLine();
        if (ImGui::SmallButton("File's geometry")) {
            VolumeSettings file = open;
            file.spacing.reset();
            file.origin.reset();
            file.orientation.clear();
            request_geometry(files, std::move(file), "the file's own geometry");
        }
        tooltip("Drop the spacing, origin and orientation corrections and read what the file states.");
    }
}

// What the values measure, as the file states it or as guessed, and the user's correction
// (scene key volume.units): a choice re-chooses the maps and the slicer's window for the units,
// one undoable edit.
bool units_controls(EditedScene& st, Message& message, PaneRects& rects) {
    struct Choice {
        UnitsSetting setting;
        const char* label;
        const char* rect;
        const char* help;
    };
    const bool stated = st.volume->value_calibration().units == StatedUnits::hounsfield ||
                        st.volume->value_calibration().units == StatedUnits::other;
    const Choice choices[] = {
        {UnitsSetting::automatic, stated ? "As the file states" : "Guess", "units_auto",
         "Believe what the file states its values measure; where it states nothing, guess from the modality and "
         "the value range."},
        {UnitsSetting::hounsfield, "HU", "units_hu", "The values are Hounsfield units: air -1000, water 0, bone 1000+."},
        {UnitsSetting::ct_stored, "CT numbers offset by 1024", "units_ct_stored",
         "The values are CT numbers stored from 0: air at 0, water at about 1024 (HU + 1024), as in the CT head."},
        {UnitsSetting::relative, "Other", "units_other", "The values have no fixed unit (MRI, microscopy): maps follow the histogram."},
    };
    ImGui::TextDisabled("Values are");
    bool changed = false;
    for (const Choice& c : choices) {
        same_line_if_room(ImGui::CalcTextSize(c.label).x + 3.0f * ImGui::GetFontSize());
        if (ImGui::RadioButton(c.label, st.scene.volume.units == c.setting) && st.scene.volume.units != c.setting) {
            const std::string maps = set_value_units(st, c.setting);
            message.say("Values set to " + std::string(c.label) + " (volume.units); " + maps + ".", false);
            changed = true;
        }
        record_rect(rects, c.rect);
        tooltip((std::string(c.help) + " Saved in the session as volume.units; re-chooses the maps and windows.").c_str());
    }
    return changed;
}

}  // namespace

bool info_pane(EditedScene& st, const LabelTool& labels, FileSession& files, Message& message, PaneRects& rects,
               const WorkerLink& link) {
    if (!ImGui::CollapsingHeader("Information", ImGuiTreeNodeFlags_DefaultOpen)) return false;
    const Scene& s = st.scene;
    const Volume& v = *st.volume;
    const VolumeFacts& f = st.facts.of(v, s.volume.units);
    const PhysicalSpace& space = v.physical_space();
    if (ImGui::BeginTable("##info", 2, ImGuiTableFlags_SizingStretchProp)) {
        const glm::ivec3 d = v.dims();
        row("name", v.name());
        row("dims", std::to_string(d.x) + " x " + std::to_string(d.y) + " x " + std::to_string(d.z) + " (" +
                        std::to_string(v.voxel_count()) + " voxels)");
        row("type", scalar_type_name(v.source_type()));
        glm::dvec3 spacing = v.spacing(), origin = space.origin;
        if (triple_field_row("spacing (mm)", "##spacing", spacing,
                             "Voxel size in mm; type a correction and press Enter (scene key volume.spacing). TIFF "
                             "stacks and image folders state none and open with 1, 1, 1."))
            request_geometry(files, [&] { VolumeSettings o = s.volume; o.spacing = spacing; return o; }(), "spacing " + triple(spacing));
        if (triple_field_row("origin (mm)", "##origin", origin,
                             "World (LPS mm) position of the first voxel's centre; type a correction and press Enter "
                             "(scene key volume.origin)."))
            request_geometry(files, [&] { VolumeSettings o = s.volume; o.origin = origin; return o; }(), "origin " + triple(origin));
        row("orientation", orientation_code(space) +
                               (space.anatomical ? "" : " (assumed: the file states no patient orientation; the Flip buttons below correct it)"));
        char range[96];
        std::snprintf(range, sizeof range, "%g .. %g", double(v.range().min), double(v.range().max));
        row("range", range);
        char pct[96];
        std::snprintf(pct, sizeof pct, "p1 %g  p50 %g  p99 %g", f.p1, f.p50, f.p99);
        row("percentiles", pct);
        row("units", f.decision.why);
        row("resident", resident_text(v, f, s.sampling.gradient_storage));
        if (link.remote && !link.stages.peak_rss_bytes.empty()) row("server memory", server_memory_text(link.stages));
        if (v.frame_count() > 1)
            row("frames", std::to_string(v.frame_count()) + " along the fourth axis; this is frame " +
                              std::to_string(s.volume.frame));
        row("source", !s.volume.path.empty() ? s.volume.path : !s.volume.phantom.empty() ? "phantom: " + s.volume.phantom : "?");
        row("modality", v.modality().empty() ? "(not in the file)" : v.modality());
        if (st.labels) label_rows(*st.labels, st.scene.labels, labels, f.decision.units == ValueUnits::hounsfield);
        ImGui::EndTable();
    }
    const bool units_changed = units_controls(st, message, rects);
    orientation_controls(st, files, rects);
    return map_defaults_controls(st, files, message) || units_changed;
}

}  // namespace vs::ui
