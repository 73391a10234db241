// The colour map maker (issue 7). Click the bar to add a key, drag a key to move it,
// right-click to delete it; the selected key gets a colour picker and a value field.
#include "colour_map_editor.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <unordered_map>

#include <imgui.h>

#include "core/maps/colour_presets.h"
#include "core/maps/map_edit.h"
#include "core/maps/map_resolve.h"
#include "core/maps/paraview_json.h"
#include "core/maps/transfer_function.h"
#include "ui/histogram_plot.h"

namespace vs {
namespace {

// Per-widget state between frames; ImGui runs on the UI thread only, so a plain map will do.
struct ColourEditorState {
    int selected = -1;
    int dragging = -1;
    std::string path = "colour_map.json";
    std::string status;
};

ColourEditorState& state_for(ImGuiID id) {
    static std::unordered_map<ImGuiID, ColourEditorState> states;
    return states[id];
}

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

bool colour_map_editor(const char* id, ColourMapSettings& map, ValueRange range) {
    ImGui::PushID(id);
    ColourEditorState& st = state_for(ImGui::GetID("state"));
    bool changed = false;
    // The keys as the renderer sees them (preset resolved, sorted, merged): every edit starts
    // from these and turns the map into explicit keys.
    std::vector<ColourKey> keys = ColourFunction(map, range).keys();
    auto commit = [&] {
        map.source = keys;
        changed = true;
    };

    const float width = std::max(ImGui::GetContentRegionAvail().x, 50.0f);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("bar", ImVec2(width, kBarHeight + kMarkerHeight),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const float pad = kMarkerHeight * 0.5f;  // room for the end markers
    const PlotFrame frame{range, origin.x + pad, origin.x + width - pad, origin.y, origin.y + kBarHeight};
    const ImVec2 mouse = ImGui::GetIO().MousePos;

    if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (auto hit = hit_key(keys, frame, mouse.x, kHitPixels)) {
            st.selected = st.dragging = int(*hit);
        } else {
            const double v = frame.value_of(mouse.x);
            st.selected = st.dragging = int(insert_sorted(keys, ColourKey{v, ColourFunction(map, range)(v)}));
            commit();
        }
    }
    if (st.dragging >= 0 && st.dragging < int(keys.size()) && ImGui::IsItemActive() &&
        ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        const double before = keys[st.dragging].value;
        move_to(keys, std::size_t(st.dragging), frame.value_of(mouse.x), range);
        if (keys[st.dragging].value != before) commit();
    }
    if (!ImGui::IsItemActive()) st.dragging = -1;
    if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right))
        if (auto hit = hit_key(keys, frame, mouse.x, kHitPixels); hit && erase_keeping_one(keys, *hit)) {
            st.selected = -1;
            commit();
        }
    if (ImGui::IsItemHovered() && st.dragging < 0)
        ImGui::SetTooltip("%.4g\nclick: add key, drag: move, right-click: delete", frame.value_of(mouse.x));

    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw_bar(draw, frame, ColourFunction(map, range));
    draw_markers(draw, frame, keys, st.selected);

    if (st.selected >= int(keys.size())) st.selected = -1;
    if (st.selected >= 0) {
        ColourKey& k = keys[std::size_t(st.selected)];
        float rgb[3] = {float(k.rgb.x), float(k.rgb.y), float(k.rgb.z)};
        if (ImGui::ColorEdit3("key colour", rgb, ImGuiColorEditFlags_Float)) {
            k.rgb = glm::clamp(glm::dvec3(rgb[0], rgb[1], rgb[2]), glm::dvec3(0.0), glm::dvec3(1.0));
            commit();
        }
        double value = k.value;
        const float speed = std::max(float(range.span()) / 500.0f, 1e-6f);
        if (ImGui::DragScalar("key value", ImGuiDataType_Double, &value, speed)) {
            move_to(keys, std::size_t(st.selected), value, range);
            commit();
        }
    } else {
        ImGui::TextDisabled("select a key to edit its colour");
    }

    int space = map.space == ColourSpace::oklab ? 1 : 0;
    const char* spaces[] = {"RGB", "Oklab"};
    ImGui::SetNextItemWidth(width * 0.3f);
    if (ImGui::Combo("interpolation", &space, spaces, 2)) {
        map.space = space == 1 ? ColourSpace::oklab : ColourSpace::rgb;
        changed = true;
    }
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
                st.selected = -1;
                changed = true;
            }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("fit to range")) {
        // ParaView's "rescale to data range": for maps written in 0..1 or for another volume.
        keys = rescale_keys(keys, range);
        commit();
    }

    const int pressed = ui::path_row("##colour_path", st.path, "import", "export");
    try {
        if (pressed == 1) {
            const NamedColourMap m = read_paraview_colour_map(st.path);
            map.source = ColourFileSource{st.path, m.keys};
            map.space = m.space;
            st.selected = -1;
            st.status = "imported \"" + m.name + "\" (" + std::to_string(m.keys.size()) + " keys)";
            changed = true;
        } else if (pressed == 2) {
            const std::string name = std::filesystem::path(st.path).stem().string();
            write_paraview_colour_map({name, map.space, keys}, st.path);
            st.status = "exported " + std::to_string(keys.size()) + " keys";
        }
    } catch (const MapFileError& e) {
        st.status = e.what();
    }
    if (!st.status.empty()) ImGui::TextWrapped("%s", st.status.c_str());
    ImGui::PopID();
    return changed;
}

}  // namespace vs
