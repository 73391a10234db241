// The colour map maker. Click the bar to add a key, drag a key to move it, right-click to
// delete it; the selected key gets a colour picker and a value field.
#include "colour_map_editor.h"

#include <algorithm>
#include <filesystem>
#include <string>

#include <imgui.h>

#include "core/maps/colour_presets.h"
#include "core/maps/map_edit.h"
#include "core/maps/map_resolve.h"
#include "core/maps/paraview_json.h"
#include "core/maps/transfer_function.h"
#include "ui/histogram_plot.h"
#include "ui/panes.h"
#include "ui/widgets.h"

namespace vs::ui {

// The keys as the renderer sees them (preset resolved, sorted, merged): every edit starts from
// these and turns the map into explicit keys.
struct ColourMapEditor::Edit {
    ColourMapSettings& map;
    ValueRange range;
    const ValueFormat& format;
    PaneRects& rects;  // where its controls were drawn, for the state dump
    std::vector<ColourKey> keys = ColourFunction(map, range).keys();
    bool changed = false;

    void commit() {
        map.source = keys;
        changed = true;
    }
};

namespace {

ImU32 to_u32(glm::dvec3 c) { return ImGui::GetColorU32(ImVec4(float(c.x), float(c.y), float(c.z), 1.0f)); }

constexpr float kBarHeight = 28.0f, kMarkerHeight = 12.0f, kHitPixels = 6.0f;

void draw_bar(ImDrawList* draw, const PlotFrame& frame, const ColourFunction& colour) {
    // Evaluated through the core's ColourFunction so the bar is exactly what renders.
    constexpr int kSteps = 128;
    for (int i = 0; i < kSteps; ++i) {
        const double x0 = frame.left + (frame.right - frame.left) * i / kSteps;
        const double x1 = frame.left + (frame.right - frame.left) * (i + 1) / kSteps;
        const ImU32 a = to_u32(colour(frame.value_of(x0))), b = to_u32(colour(frame.value_of(x1)));
        draw->AddRectFilledMultiColor(ImVec2(float(x0), float(frame.top)), ImVec2(float(x1) + 0.5f, float(frame.bottom)),
                                      a, b, b, a);
    }
    draw->AddRect(ImVec2(float(frame.left), float(frame.top)), ImVec2(float(frame.right), float(frame.bottom)),
                  ImGui::GetColorU32(ImGuiCol_Border));
}

void draw_markers(ImDrawList* draw, const PlotFrame& frame, const std::vector<ColourKey>& keys, int selected) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const float x = float(frame.x_of(keys[i].value));
        if (x < frame.left - 1 || x > frame.right + 1) continue;
        const float y = float(frame.bottom);
        const ImVec2 a(x, y), b(x - kMarkerHeight * 0.5f, y + kMarkerHeight), c(x + kMarkerHeight * 0.5f, y + kMarkerHeight);
        draw->AddTriangleFilled(a, b, c, to_u32(keys[i].rgb));
        const bool is_selected = int(i) == selected;
        draw->AddTriangle(a, b, c, is_selected ? IM_COL32(255, 200, 0, 255) : IM_COL32(128, 128, 128, 255),
                          is_selected ? 2.5f : 1.0f);
    }
}

}  // namespace

bool ColourMapEditor::draw(ColourMapSettings& map, ValueRange range, const ValueFormat& format, PaneRects& rects) {
    ImGui::PushID(id_.c_str());
    Edit edit{map, range, format, rects};
    const float width = std::max(ImGui::GetContentRegionAvail().x, 50.0f);
    bar(edit, width);
    key_fields(edit);
    source_row(edit, width);
    file_row(edit);
    ImGui::PopID();
    return edit.changed;
}

void ColourMapEditor::bar(Edit& edit, float width) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("bar", ImVec2(width, kBarHeight + kMarkerHeight),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    record_rect(edit.rects, "colour_bar");
    const float pad = kMarkerHeight * 0.5f;  // room for the end markers
    const PlotFrame frame{edit.range, origin.x + pad, origin.x + width - pad, origin.y, origin.y + kBarHeight};
    bar_mouse(edit, frame);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw_bar(draw, frame, ColourFunction(edit.map, edit.range));
    draw_markers(draw, frame, edit.keys, selected_);
}

void ColourMapEditor::bar_mouse(Edit& edit, const PlotFrame& frame) {
    std::vector<ColourKey>& keys = edit.keys;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (auto hit = hit_key(keys, frame, mouse.x, kHitPixels)) {
            selected_ = dragging_ = int(*hit);
        } else {
            const double v = edit.format.round(frame.value_of(mouse.x));
            const std::size_t i = insert_sorted(keys, ColourKey{v, ColourFunction(edit.map, edit.range)(v)});
            move_to(keys, i, v, edit.range, edit.format.min_gap);
            selected_ = dragging_ = int(i);
            edit.commit();
        }
    }
    if (dragging_ >= 0 && dragging_ < int(keys.size()) && ImGui::IsItemActive() &&
        ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        const double before = keys[dragging_].value;
        move_to(keys, std::size_t(dragging_), edit.format.round(frame.value_of(mouse.x)), edit.range,
                edit.format.min_gap);
        if (keys[dragging_].value != before) edit.commit();
    }
    if (!ImGui::IsItemActive()) dragging_ = -1;
    if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right))
        if (auto hit = hit_key(keys, frame, mouse.x, kHitPixels); hit && erase_keeping_one(keys, *hit)) {
            selected_ = -1;
            edit.commit();
        }
    if (ImGui::IsItemHovered() && dragging_ < 0)
        tooltip_above((edit.format.text(frame.value_of(mouse.x)) + "\nclick: add key, drag: move, right-click: delete")
                          .c_str());
}

// Both rows are drawn whether a key is selected or not (disabled without one), so selecting a
// key moves nothing under the mouse.
void ColourMapEditor::key_fields(Edit& edit) {
    if (selected_ >= int(edit.keys.size())) selected_ = -1;
    const bool none = selected_ < 0;
    ColourKey blank{0.0, glm::dvec3(0.5)};
    ColourKey& k = none ? blank : edit.keys[std::size_t(selected_)];
    if (none) ImGui::BeginDisabled();
    float rgb[3] = {float(k.rgb.x), float(k.rgb.y), float(k.rgb.z)};
    // No swatch tooltip: it would open over the value field below.
    if (ImGui::ColorEdit3("key colour", rgb, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_NoTooltip) && !none) {
        k.rgb = glm::clamp(glm::dvec3(rgb[0], rgb[1], rgb[2]), glm::dvec3(0.0), glm::dvec3(1.0));
        edit.commit();
    }
    record_rect(edit.rects, "colour_key_colour");
    tooltip(none ? "Select a key (click the bar) to edit its colour and value." : nullptr);
    double value = k.value;
    const float speed = float(std::max(double(edit.range.span()) / 500.0, edit.format.step));
    if (ImGui::DragScalar("key value", ImGuiDataType_Double, &value, speed, nullptr, nullptr,
                          none ? "-" : edit.format.printf.c_str()) && !none) {
        move_to(edit.keys, std::size_t(selected_), edit.format.round(value), edit.range, edit.format.min_gap);
        edit.commit();
    }
    record_rect(edit.rects, "colour_key_value");
    if (none) ImGui::EndDisabled();
}

void ColourMapEditor::source_row(Edit& edit, float width) {
    ColourMapSettings& map = edit.map;
    const ValueRange range = edit.range;
    int space = map.space == ColourSpace::oklab ? 1 : 0;
    const char* spaces[] = {"RGB", "Oklab"};
    ImGui::SetNextItemWidth(width * 0.3f);
    if (ImGui::Combo("interpolation", &space, spaces, 2)) {
        map.space = space == 1 ? ColourSpace::oklab : ColourSpace::rgb;
        edit.changed = true;
    }
    record_rect(edit.rects, "colour_interpolation");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(width * 0.3f);
    const auto* preset = std::get_if<ColourPresetSource>(&map.source);
    const std::string preset_name = preset ? preset->name : "";
    const std::string current =
        preset ? preset_name : (std::holds_alternative<ColourFileSource>(map.source) ? "(file)" : "(custom)");
    if (ImGui::BeginCombo("preset", current.c_str())) {
        for (const ColourPreset& p : colour_presets())
            if (ImGui::Selectable(p.name.c_str(), p.name == preset_name)) {
                map.source = ColourPresetSource{p.name};
                map.space = p.space;
                selected_ = -1;
                edit.changed = true;
            }
        ImGui::EndCombo();
    }
    same_line_if_room(ImGui::CalcTextSize("fit to range").x + 2.0f * ImGui::GetStyle().FramePadding.x);
    if (ImGui::Button("fit to range")) {
        // ParaView's "rescale to data range": for maps written in 0..1 or for another volume.
        edit.keys = rescale_keys(edit.keys, range);
        edit.commit();
    }
}

void ColourMapEditor::file_row(Edit& edit) {
    ColourMapSettings& map = edit.map;
    const int pressed = path_row("##colour_path", path_, "import", "export");
    try {
        if (pressed == 1) {
            const NamedColourMap m = read_paraview_colour_map(path_);
            map.source = ColourFileSource{path_, m.keys};
            map.space = m.space;
            selected_ = -1;
            status_ = "imported \"" + m.name + "\" (" + std::to_string(m.keys.size()) + " keys)";
            edit.changed = true;
        } else if (pressed == 2) {
            const std::string name = std::filesystem::path(path_).stem().string();
            write_paraview_colour_map({name, map.space, edit.keys}, path_);
            status_ = "exported " + std::to_string(edit.keys.size()) + " keys";
        }
    } catch (const MapFileError& e) {
        status_ = e.what();
    }
    if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
}

}  // namespace vs::ui
