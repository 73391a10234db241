// Quitting and replacing the session with unsaved changes: the Save / Discard / Cancel prompt.
#include "explorer.h"

#include <filesystem>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "ui/panes.h"
#include "ui/widgets.h"

namespace vs::ui {

bool Explorer::has_unsaved_changes() const { return state.volume && scene_key(state.scene) != saved_key_; }

void Explorer::mark_saved() { saved_key_ = scene_key(state.scene); }

void Explorer::request_quit() {
    if (!has_unsaved_changes()) {
        quit_confirmed_ = true;
        return;
    }
    ask_before(PendingQuit{});
}

void Explorer::ask_before(PendingAction action) {
    pending_ = std::move(action);
    ask_unsaved_ = true;
}

// Nothing waits any more; a field that named the file to open goes back to the one that is open.
void Explorer::drop_pending() {
    if (pending_ && std::holds_alternative<PendingOpen>(*pending_)) state.files.open_path = state.files.opened_path;
    pending_.reset();
}

void Explorer::proceed() {
    if (!pending_) return;
    const PendingAction action = std::move(*pending_);
    pending_.reset();
    if (std::holds_alternative<PendingQuit>(action)) quit_confirmed_ = true;
    else if (const PendingOpen& open = std::get<PendingOpen>(action); open.on_server) open_server_scene_now(open.path);
    else open_now(open.path);
}

// The prompt's Save went to Save As (no file of the user's own yet): once the dialog closes, go
// on when it saved, else (cancelled, or the save failed) keep the session as it is.
void Explorer::finish_save_for_prompt() {
    if (!saving_for_prompt_ || save_as_shown_ || state.files.save_as_open) return;
    saving_for_prompt_ = false;
    if (!has_unsaved_changes()) proceed();
    else drop_pending();
}

void Explorer::unsaved_changes_window() {
    if (ask_unsaved_) {
        ImGui::OpenPopup("Unsaved changes");
        ask_unsaved_ = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.8f, 34.0f * ImGui::GetFontSize()), 0.0f));
    unsaved_shown_ = ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_NoSavedSettings);
    if (!unsaved_shown_) return;
    if (!pending_) {  // nothing waits any more (answered elsewhere)
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    const std::string& scene = state.files.scene_path;
    const std::string what = scene.empty() ? "The scene" : std::filesystem::path(scene).filename().string();
    const std::string then = std::holds_alternative<PendingQuit>(*pending_)
                                 ? "before quitting?"
                                 : "before opening " +
                                       std::filesystem::path(std::get<PendingOpen>(*pending_).path).filename().string() + "?";
    ImGui::TextWrapped("%s has changes that are not saved. Save them %s", what.c_str(), then.c_str());
    ImGui::Spacing();
    if (ImGui::Button("Save")) {
        ImGui::CloseCurrentPopup();
        save();
        if (state.files.save_as_open) saving_for_prompt_ = true;  // Save As asks for a file first
        else if (!has_unsaved_changes()) proceed();
        else drop_pending();  // the save failed: its message says why, and nothing is lost
    }
    record_rect(state.rects, "unsaved_save");
    tooltip("Save the session (as Ctrl+S does), then go on.");
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
        ImGui::CloseCurrentPopup();
        proceed();
    }
    record_rect(state.rects, "unsaved_discard");
    tooltip("Go on without saving: the changes are lost.");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
        ImGui::CloseCurrentPopup();
        drop_pending();
    }
    record_rect(state.rects, "unsaved_cancel");
    tooltip("Keep the session open as it is (Esc).");
    const ImVec2 pos = ImGui::GetWindowPos();
    record_rect(state.rects, "unsaved_dialog", pos, ImVec2(pos.x + ImGui::GetWindowWidth(), pos.y + ImGui::GetWindowHeight()));
    ImGui::EndPopup();
}

}  // namespace vs::ui
