// The Open dialog's window: a folder field with Up, places on the left, the entries on the
// right (double-click enters a folder or opens a file), the preview and Open / Cancel.
#include "file_browser.h"

#include <filesystem>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/io/volume_info.h"
#include "ui/panes.h"
#include "ui/session/file_browser_model.h"

namespace vs::ui {
namespace fs = std::filesystem;

void FileBrowser::open(const std::string& folder) {
    std::error_code ec;
    enter(folder.empty() ? fs::current_path(ec).string() : folder);
    open_requested_ = true;
}

void FileBrowser::enter(const std::string& folder) {
    std::error_code ec;
    const fs::path abs = fs::absolute(folder, ec).lexically_normal();
    try {
        entries_ = list_folder(abs.string(), all_files_);
        folder_ = abs.string();
        error_.clear();
    } catch (const std::exception& e) {
        error_ = e.what();
    }
    folder_field_ = folder_;
    selected_ = -1;
    preview_job_.reset();
    preview_.clear();
}

std::string FileBrowser::chosen_path() const {
    if (selected_ < 0 || selected_ >= int(entries_.size())) return {};
    return (fs::path(folder_) / entries_[std::size_t(selected_)].name).string();
}

void FileBrowser::select(int i) {
    selected_ = i;
    preview_job_.reset();
    preview_.clear();
    const BrowserEntry& e = entries_[std::size_t(i)];
    if (e.kind == EntryKind::volume || e.kind == EntryKind::dicom_folder) {
        Scene s;
        s.volume.path = chosen_path();
        preview_ = "reading...";
        preview_job_ = std::make_unique<VolumeLoadJob>(std::move(s), e.name);
    } else if (e.kind == EntryKind::scene) {
        preview_ = "A scene file: opens with its volume, maps, seeds and view.";
    } else if (e.kind == EntryKind::folder) {
        preview_ = "A folder: double-click to enter it (a folder of numbered images opens as one volume).";
    }
}

std::string FileBrowser::draw(const std::vector<std::string>& recent, PaneRects& rects) {
    if (open_requested_) {
        ImGui::OpenPopup(title_.c_str());
        open_requested_ = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(display.x * 0.8f, display.y * 0.8f), ImGuiCond_Always);
    if (!ImGui::BeginPopupModal(title_.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoResize |
                                                     ImGuiWindowFlags_NoMove)) {
        preview_job_.reset();
        return {};
    }
    std::string chosen;
    if (preview_job_ && preview_job_->done()) {
        preview_ = preview_job_->result() ? describe_volume(*preview_job_->result()->volume) : preview_job_->error();
        preview_job_.reset();
    }
    // The folder row.
    if (ImGui::Button("Up")) enter(fs::path(folder_).parent_path().string());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("all files").x - 3.0f * ImGui::GetFrameHeight());
    if (ImGui::InputText("##folder", &folder_field_, ImGuiInputTextFlags_EnterReturnsTrue)) enter(folder_field_);
    record_rect(rects, "browser_folder");
    ImGui::SameLine();
    if (ImGui::Checkbox("all files", &all_files_)) enter(folder_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Off: only what the loaders read (volumes, DICOM folders, scenes).");
    if (!error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error_.c_str());

    const float bottom = 9.0f * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetFrameHeightWithSpacing();
    const float list_h = std::max(ImGui::GetContentRegionAvail().y - bottom, 4.0f * ImGui::GetFrameHeight());
    ImGui::BeginChild("##places", ImVec2(ImGui::GetContentRegionAvail().x * 0.25f, list_h), true);
    ImGui::TextDisabled("Places");
    for (const std::string& p : browser_places(recent, fs::current_path().string()))
        if (ImGui::Selectable(p.c_str(), p == folder_)) enter(p);
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("##entries", ImVec2(0.0f, list_h), true);
    for (int i = 0; i < int(entries_.size()); ++i) {
        const BrowserEntry& e = entries_[std::size_t(i)];
        const bool is_folder = e.kind == EntryKind::folder;
        const std::string label = e.kind == EntryKind::dicom_folder ? "[DICOM] " + e.name + "/"
                                  : is_folder                        ? e.name + "/"
                                                                     : e.name;
        if (ImGui::Selectable(label.c_str(), i == selected_, ImGuiSelectableFlags_AllowDoubleClick)) {
            if (i != selected_) select(i);
            if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
                if (is_folder) {
                    enter(chosen_path());
                    break;
                }
                chosen = chosen_path();
            }
        }
        record_rect(rects, ("browser:" + e.name).c_str());
    }
    if (entries_.empty()) ImGui::TextDisabled("No volumes or scenes here (tick \"all files\" to see everything).");
    ImGui::EndChild();

    ImGui::BeginChild("##preview", ImVec2(0.0f, 8.0f * ImGui::GetTextLineHeightWithSpacing()), true);
    ImGui::TextUnformatted(preview_.empty() ? "Select a volume to see its dimensions, type and values." : preview_.c_str());
    ImGui::EndChild();
    const bool can_open = selected_ >= 0 && entries_[std::size_t(selected_)].kind != EntryKind::folder;
    if (!can_open) ImGui::BeginDisabled();
    if (ImGui::Button("Open")) chosen = chosen_path();
    if (!can_open) ImGui::EndDisabled();
    record_rect(rects, "browser_open");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) ImGui::CloseCurrentPopup();
    if (!chosen.empty()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return chosen;
}

}  // namespace vs::ui
