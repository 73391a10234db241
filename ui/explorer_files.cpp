// The explorer's file actions: Save, the Save As dialog, the Open browser and image export.
#include "explorer.h"

#include <algorithm>
#include <filesystem>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/scene_file/scene_json.h"
#include "core/util/image_io.h"
#include "ui/remote/file_messages.h"
#include "ui/remote/remote_folders.h"
#include "ui/session/label_sync.h"
#include "ui/remote/remote_worker.h"
#include "ui/session/seed_edits.h"
#include "ui/session/session_files.h"

namespace vs::ui {

void Explorer::save_scene(const std::string& raw_path) {
    const std::string path = trimmed_path(raw_path);
    if (path.empty()) return state.say("Type a scene file name (name.vseeds.json) to save to.", true);
    try {
        save_scene_file(state.scene, path);
        SessionView view{std::nullopt, state.seeds.selected, seed_numbers(state.scene, state.seeds)};
        if (state.slicer.placed) view.plane = state.slicer.plane;
        // Connected, the scene names the volume by the server's path: the session says which
        // server that path is on, so a local open that cannot find it can say where it is.
        if (remote_) view.server = remote_->link().server;
        save_session_view(path, view);
        state.files.scene_path = path;
        state.files.scene_path_owned = true;
        mark_saved();
        std::error_code ec;
        state.say("Saved the scene to " + std::filesystem::absolute(path, ec).string() + ".", false);
    } catch (const std::exception& e) {
        state.say(e.what(), true);
    }
}

void Explorer::save() {
    const FileSession& f = state.files;
    // A typed name differs from the opened file: the user chose it, so it is theirs to write.
    const bool opened_here = !f.opened_scene.empty() && f.scene_path == f.opened_scene;
    if (f.scene_path.empty() || (opened_here && !f.scene_path_owned)) return ask_save_as();
    save_scene(f.scene_path);
}

void Explorer::ask_save_as() {
    std::error_code ec;
    state.files.save_as_path = save_as_proposal(state.files.scene_path, std::filesystem::current_path(ec).string());
    state.files.save_as_open = true;
}

// The in-app browser, starting in the session's folder (or the working folder); while
// connected, the server's folders, from the root it shows.
void Explorer::show_open_dialog() {
    if (remote_) {
        if (!remote_->link().connected)
            return state.say("Not connected: the server's files show once Reconnect has connected again.", true);
        if (!remote_->offers(server::kListFilesFeature))
            return state.say("This vseeds-server does not list its files (an older version): start the newer one, or "
                             "disconnect and open a file here.", true);
        browser_.use(remote_folders_);
        return browser_.open("");
    }
    browser_.use(local_folders_);
    std::error_code ec;
    const std::string& scene_path = state.files.scene_path;
    const std::string folder = scene_path.empty() ? std::filesystem::current_path(ec).string()
                                                  : std::filesystem::absolute(scene_path, ec).parent_path().string();
    browser_.open(folder);
}

void Explorer::show_label_map_dialog() {
    if (remote_) return state.say(std::string(kNoLabelsOverConnection) + ".", true);
    std::error_code ec;
    const std::string& labels = state.scene.labels.path;
    const std::string& volume = state.scene.volume.path;
    const std::string& near = !labels.empty() ? labels : volume;
    const std::string folder = near.empty() ? std::filesystem::current_path(ec).string()
                                            : std::filesystem::absolute(near, ec).parent_path().string();
    labels_pane_.browse(folder);
}

void Explorer::save_as_window() {
    FileSession& f = state.files;
    if (f.save_as_open) {
        ImGui::OpenPopup("Save As");
        f.save_as_open = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.8f, 44.0f * ImGui::GetFontSize()), 0.0f));
    save_as_shown_ = ImGui::BeginPopupModal("Save As", nullptr, ImGuiWindowFlags_NoSavedSettings);
    if (!save_as_shown_) return;
    if (!f.scene_path_owned && !f.scene_path.empty())
        ImGui::TextWrapped("%s is not your own session (a shipped example or a file you cannot write): save a copy.",
                           f.scene_path.c_str());
    ImGui::TextUnformatted("Scene file:");
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##save_as_path", &f.save_as_path, ImGuiInputTextFlags_EnterReturnsTrue);
    record_rect(state.rects, "save_as_field");
    if (ImGui::Button("Save") || enter) {
        save_scene(f.save_as_path);
        if (!state.message.error) ImGui::CloseCurrentPopup();
    }
    record_rect(state.rects, "save_as_save");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) ImGui::CloseCurrentPopup();
    record_rect(state.rects, "save_as_dialog", ImGui::GetWindowPos(),
                ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowWidth(),
                       ImGui::GetWindowPos().y + ImGui::GetWindowHeight()));
    ImGui::EndPopup();
}

void Explorer::export_image(const std::string& raw_path) {
    std::error_code ec;
    const FileSession& f = state.files;
    const std::string path = export_path_for(trimmed_path(raw_path), f.scene_path_owned ? f.scene_path : "",
                                             std::filesystem::current_path(ec).string());
    if (!is_supported_image_path(path))
        return state.say("Export needs a file name ending in .png, .exr, .tif or .tiff.", true);
    if (!shown_image_) return state.say("Nothing has been rendered yet.", true);
    try {
        write_image(*shown_image_, path);
        state.files.export_path = path;  // shown in the field: the absolute path written
        state.say("Exported the image to " + path + (worker_->busy() ? " (a newer render is still running)." : "."),
                  false);
    } catch (const std::exception& e) {
        state.say(e.what(), true);
    }
}

}  // namespace vs::ui
