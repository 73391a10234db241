// The menu bar over the files bar: File, Edit (undo and redo), View and Help, each item naming
// its shortcut; every action goes through the Explorer like its key does.
#include <imgui.h>

#include "ui/explorer.h"
#include "ui/panes.h"
#include "ui/session/geometry_edits.h"

namespace vs::ui {

void menu_bar(Explorer& ex) {
    ExplorerState& st = ex.state;
    ViewToggles& view = st.view;
    if (!ImGui::BeginMenuBar()) return;
    const bool file_open = ImGui::BeginMenu("File");
    record_rect(st.rects, "menu_file");
    if (file_open) {
        if (ImGui::MenuItem("Open...", "Ctrl+O")) ex.show_open_dialog();
        if (ImGui::MenuItem("Open label map...", nullptr, false, bool(st.volume))) ex.show_label_map_dialog();
        record_rect(st.rects, "menu_open_labels");
        if (ImGui::MenuItem("Connect...")) ex.show_connect_dialog();
        if (ImGui::MenuItem("Save", "Ctrl+S", false, bool(st.volume))) ex.save();
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S", false, bool(st.volume))) ex.ask_save_as();
        if (ImGui::MenuItem("Export image", "Ctrl+E", false, bool(st.volume))) ex.export_image(st.files.export_path);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) ex.request_quit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z", false, ex.can_undo())) ex.undo();
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z / Ctrl+Y", false, ex.can_redo())) ex.redo();
        ImGui::EndMenu();
    }
    const bool view_open = ImGui::BeginMenu("View");
    record_rect(st.rects, "menu_view");
    if (view_open) {
        ImGui::MenuItem("Slice plane in 3D", "P", &view.show_slice_plane);
        ImGui::MenuItem("Show Mapping", nullptr, &view.show_mapping);
        if (ImGui::MenuItem("Frame selected seed", "F", false, st.seeds.selected >= 0)) view.frame_seed_requested = true;
        ImGui::Separator();
        // The orientation fixes for files that state none (or state it wrongly): undoable edits.
        constexpr const char* kRects[3] = {"menu_flip_lr", "menu_flip_ap", "menu_flip_si"};
        for (int pair = 0; pair < 3; ++pair) {
            if (ImGui::MenuItem(kFlips[pair].name, nullptr, false, bool(st.volume))) request_flip(st, st.files, pair);
            record_rect(st.rects, kRects[pair]);
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        ImGui::MenuItem("Keyboard and mouse", "F1", &view.show_help);
        ImGui::EndMenu();
    }
    record_rect(st.rects, "menu_bar", ImGui::GetWindowPos(),
                ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowWidth(), ImGui::GetWindowPos().y + ImGui::GetFrameHeight()));
    ImGui::EndMenuBar();
}

}  // namespace vs::ui
