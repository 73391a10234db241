// The help overlay's table.
#include "help_overlay.h"

#include <algorithm>

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace vs::ui {

const HelpRow kHelpRows[] = {
    {"Slicer", "click on the slice", "plant a new seed there (never moves an existing one)"},
    {"Slicer", "drag a seed's cross", "move that seed in the plane"},
    {"Slicer", "drag a seed's circle", "set that seed's radius r"},
    {"Slicer", "drag elsewhere", "turn the plane (arcball)"},
    {"Slicer", "shift-drag", "pan the plane"},
    {"Slicer", "wheel", "move the plane along its normal"},
    {"Slicer", "right-drag", "window/level: left/right narrows/widens the window, up/down lowers/raises the level"},
    {"Slicer", "ctrl+click", "select the label under the pointer in the Labels pane (with a label map)"},
    {"Render", "drag", "orbit the camera"},
    {"Render", "right-drag", "pan the camera"},
    {"Render", "wheel", "zoom"},
    {"Render", "ctrl-click", "plant a new seed on the surface under the cursor"},
    {"Render", "ctrl-drag", "slide the selected seed over the first visible surface"},
    {"Render", "shift+A / P / L / R / S / I", "standard views (anterior, posterior, left, right, superior, inferior)"},
    {"Anywhere", "Ctrl+Z", "undo the last edit (a whole drag is one edit)"},
    {"Anywhere", "Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"Anywhere", "Ctrl+O / Ctrl+S / Ctrl+Shift+S", "open / save / save as"},
    {"Anywhere", "Ctrl+E", "export the rendered image"},
    {"Anywhere", "Ctrl+Q", "quit (asks first when changes are unsaved)"},
    {"Anywhere", "F", "frame the selected seed in the render view"},
    {"Anywhere", "R", "reset the view"},
    {"Anywhere", "C", "cut-away on/off"},
    {"Anywhere", "P", "slice plane in the render view on/off"},
    {"Anywhere", "Delete", "delete the selected seed"},
    {"Anywhere", "F1 or ?", "this help"},
    {"View menu", "Flip L-R / A-P / S-I", "mirror or turn the volume when its file states no orientation (the CT head "
                                          "opens upside down: Flip S-I), or states it wrongly; Ctrl+Z undoes it"},
    {"r field", "drag / Shift-drag / Alt-drag", "change r: normal, 10x coarser, 100x finer; Ctrl-click types"},
    {"Pane borders", "drag", "resize the panes (remembered)"},
};
const int kHelpRowCount = int(sizeof kHelpRows / sizeof kHelpRows[0]);

void help_overlay(bool& open) {
    if (!open) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.9f, 50.0f * ImGui::GetFontSize()), 0.0f));
    ImGui::SetNextWindowBgAlpha(0.94f);
    if (ImGui::Begin("Keyboard and mouse (F1)", &open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                                          ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize)) {
        if (ImGui::BeginTable("help", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
            for (int i = 0; i < kHelpRowCount; ++i) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextDisabled("%s", kHelpRows[i].where);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(kHelpRows[i].input);
                ImGui::TableNextColumn();
                ImGui::TextWrapped("%s", kHelpRows[i].action);
            }
            ImGui::EndTable();
        }
        if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) open = false;
    }
    ImGui::End();
}

}  // namespace vs::ui
