// Standard views (core/view/standard_views.h) as buttons and shift+letter keys; the slicer's
// orientation and window/level controls.
#include "view_buttons.h"

#include <algorithm>
#include <iterator>
#include <optional>
#include <string>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "ui/panes.h"
#include "ui/session/view_actions.h"
#include "ui/session/volume_facts.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

// Continues the line when an item `width` wide still fits in the window, else starts a new one,
// so narrow panes wrap the toolbar instead of clipping its end.
void same_line_if_fits(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    const float used = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
    if (used + width <= right) ImGui::SameLine();
}

}  // namespace

bool view_buttons(EditedScene& st, SlicerState& slicer, PaneRects& rects) {
    bool changed = false;
    for (const StandardView v : kStandardViews) {
        ImGui::SameLine(0.0f, v == StandardView::anterior ? -1.0f : 2.0f);
        const std::string id = std::string(standard_view_letter(v)) + "##view";
        if (ImGui::SmallButton(id.c_str())) {
            show_standard_view(st, slicer, v);
            changed = true;
        }
        record_rect(rects, (std::string("view ") + standard_view_letter(v)).c_str());
        const std::string tip = std::string("View from ") + standard_view_name(v) + " (shift+" +
                                standard_view_letter(v) + ")." +
                                (st.volume->physical_space().anatomical
                                     ? ""
                                     : "\nThis file states no patient orientation: the grid's axes are taken as LPS.");
        tooltip(tip.c_str());
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("Reset view")) {
        reset_to_opened_view(st, slicer);
        changed = true;
    }
    tooltip("Back to the camera the scene opened with (R).");
    return changed;
}

bool standard_view_keys(EditedScene& st, SlicerState& slicer) {
    if (!ImGui::GetIO().KeyShift || ImGui::GetIO().KeyCtrl) return false;
    constexpr int keys[] = {GLFW_KEY_A, GLFW_KEY_P, GLFW_KEY_L, GLFW_KEY_R, GLFW_KEY_S, GLFW_KEY_I};
    for (std::size_t i = 0; i < std::size(keys); ++i) {
        if (ImGui::IsKeyPressed(keys[i], false)) {
            show_standard_view(st, slicer, kStandardViews[i]);
            return true;
        }
    }
    return false;
}

void slicer_toolbar(EditedScene& st, SlicerState& sl, PaneRects& rects) {
    SlicerLook& look = sl.look;
    const Volume& v = *st.volume;
    constexpr const char* names[] = {"Axial", "Coronal", "Sagittal", "View"};
    constexpr const char* tips[] = {"Axial plane through the data centre, seen from the feet (patient left on the right).",
                                 "Coronal plane through the data centre, seen from the front.",
                                 "Sagittal plane through the data centre, seen from the patient's left.",
                                 "The plane through the data centre facing the render view (the paper's slicer)."};
    // The highlight says which plane is shown, not which button was pressed last.
    const std::optional<SlicerOrientation> shown = sl.highlighted =
        sl.placed ? shown_orientation(st.scene, v, sl.plane, look.orientation) : look.orientation;
    for (int i = 0; i < 4; ++i) {
        if (i) ImGui::SameLine(0.0f, 2.0f);
        const bool on = shown && int(*shown) == i;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::SmallButton(names[i])) {
            look.orientation = SlicerOrientation(i);
            sl.placed = false;
        }
        if (on) ImGui::PopStyleColor();
        record_rect(rects, (std::string("slicer ") + names[i]).c_str());
        tooltip(tips[i]);
    }
    ImGui::SameLine();
    if (checkbox("Colour map", look.colour_map, "Colour the slice with the render's colour map instead of greyscale "
                 "window/level."))
        sl.maps_changed = true;
    if (look.colour_map) return;
    ensure_slicer_window(st, sl);
    const float speed = std::max(v.range().span() / 1000.0f, 1e-6f);
    float wl[2] = {float(look.window.width), float(look.window.level)};
    const float font = ImGui::GetFontSize();
    same_line_if_fits(11.0f * font);
    ImGui::SetNextItemWidth(9.0f * font);
    if (ImGui::DragFloat2("W/L", wl, speed, 0.0f, 0.0f, "%.0f")) {
        look.window = {double(wl[1]), std::max(double(wl[0]), double(speed))};
        sl.maps_changed = true;
    }
    record_rect(rects, "slicer window");
    tooltip("Window width and level in data units. Right-drag in the slice: left/right narrows/widens the window, "
            "up/down lowers/raises the level.");
    // CT windows in the data's own numbers: HU as they are, stored CT shifted by its offset.
    const std::optional<double> offset = hounsfield_offset(st.facts.of(v, st.scene.volume.units).units);
    same_line_if_fits(7.0f * font);
    ImGui::SetNextItemWidth(7.0f * font);
    if (ImGui::BeginCombo("##window preset", offset ? "CT window" : "Levels")) {
        if (offset)
            for (const WindowPreset& p : ct_window_presets())
                if (ImGui::Selectable(p.name.c_str())) {
                    look.window = {p.window.level + *offset, p.window.width};
                    sl.maps_changed = true;
                }
        if (ImGui::Selectable("Auto (1-99 %)")) {
            look.window = percentile_window(v);
            sl.maps_changed = true;
        }
        ImGui::EndCombo();
    }
    record_rect(rects, "slicer window preset");
    tooltip(!offset ? "Auto-levels: black and white at the 1st and 99th percentiles of the values."
            : *offset == 0.0 ? "CT windows in Hounsfield units, or auto-levels from the 1st to the 99th percentile."
                             : "CT windows moved into this data's CT numbers (HU + 1024), or auto-levels from the 1st "
                               "to the 99th percentile.");
}

}  // namespace vs::ui
