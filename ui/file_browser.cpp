// The Open dialog's window: a folder field with Up, places on the left, the entries on the
// right (double-click enters a folder or opens a file), the preview and Open / Cancel.
#include "file_browser.h"

#include <filesystem>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/io/volume_info.h"
#include "core/util/memory_budget.h"
#include "ui/panes.h"
#include "ui/session/file_browser_model.h"

namespace vs::ui {

void FileBrowser::open(const std::string& folder) {
    enter(folder);
    open_requested_ = true;
}

void FileBrowser::enter(const std::string& folder) {
    model_.enter(folder);
    take_listing();
}

// What a listing that came changes: the folder field and the preview of a selection gone.
void FileBrowser::take_listing() {
    if (model_.listing()) return;
    folder_field_ = model_.folder();
    if (model_.selected() < 0) {
        preview_job_.reset();
        preview_.clear();
    }
}

void FileBrowser::select(int i) {
    model_.select(i);
    preview_job_.reset();
    preview_.clear();
    const BrowserEntry& e = *model_.selected_entry();
    const bool local = model_.source().local();
    const bool volume = e.kind == EntryKind::volume || e.kind == EntryKind::dicom_folder;
    if (volume && local) {
        Scene s;
        s.volume.path = model_.chosen_path();
        preview_ = "reading...";
        preview_job_ = std::make_unique<VolumeLoadJob>(std::move(s), e.name);
    } else if (volume) {
        preview_ = "A volume on the server" + (e.bytes ? " (" + format_bytes(e.bytes) + ")" : std::string()) +
                   ". The server holds one volume: another one opens in a vseeds-server started on it.";
    } else if (e.kind == EntryKind::scene) {
        preview_ = local ? "A scene file: opens with its volume, maps, seeds and view."
                         : "A scene file on the server: opens with its maps, seeds and view if it shows the volume the "
                           "server holds.";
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
    if (model_.poll()) take_listing();
    if (preview_job_ && preview_job_->done()) {
        preview_ = preview_job_->result() ? describe_volume(*preview_job_->result()->volume) : preview_job_->error();
        preview_job_.reset();
    }
    // The folder row.
    const bool can_go_up = model_.can_go_up();
    if (!can_go_up) ImGui::BeginDisabled();
    if (ImGui::Button("Up")) {
        model_.up();
        take_listing();
    }
    if (!can_go_up) ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("all files").x - 3.0f * ImGui::GetFrameHeight());
    if (ImGui::InputText("##folder", &folder_field_, ImGuiInputTextFlags_EnterReturnsTrue)) enter(folder_field_);
    record_rect(rects, "browser_folder");
    ImGui::SameLine();
    bool all_files = model_.all_files();
    if (ImGui::Checkbox("all files", &all_files)) {
        model_.set_all_files(all_files);
        take_listing();
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Off: only what the loaders read (volumes, DICOM folders, scenes).");
    if (!model_.source().local()) ImGui::TextDisabled("The server's files (the volume stays there).");
    if (!model_.error().empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", model_.error().c_str());

    const float bottom = 9.0f * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetFrameHeightWithSpacing();
    const float list_h = std::max(ImGui::GetContentRegionAvail().y - bottom, 4.0f * ImGui::GetFrameHeight());
    ImGui::BeginChild("##places", ImVec2(ImGui::GetContentRegionAvail().x * 0.25f, list_h), true);
    ImGui::TextDisabled("Places");
    for (const std::string& p : model_.source().places(recent))
        if (ImGui::Selectable(p.c_str(), p == model_.folder())) enter(p);
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("##entries", ImVec2(0.0f, list_h), true);
    const std::vector<BrowserEntry>& entries = model_.entries();
    for (int i = 0; i < int(entries.size()); ++i) {
        const BrowserEntry& e = entries[std::size_t(i)];
        const bool is_folder = e.kind == EntryKind::folder;
        const std::string label = e.kind == EntryKind::dicom_folder ? "[DICOM] " + e.name + "/"
                                  : is_folder                        ? e.name + "/"
                                                                     : e.name;
        if (ImGui::Selectable(label.c_str(), i == model_.selected(), ImGuiSelectableFlags_AllowDoubleClick)) {
            if (i != model_.selected()) select(i);
            if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
                if (is_folder) {
                    enter(model_.chosen_path());
                    break;
                }
                chosen = model_.chosen_path();
            }
        }
        record_rect(rects, ("browser:" + e.name).c_str());
    }
    if (model_.listing()) ImGui::TextDisabled("listing...");
    else if (entries.empty()) ImGui::TextDisabled("No volumes or scenes here (tick \"all files\" to see everything).");
    ImGui::EndChild();

    ImGui::BeginChild("##preview", ImVec2(0.0f, 8.0f * ImGui::GetTextLineHeightWithSpacing()), true);
    ImGui::TextUnformatted(preview_.empty() ? "Select a volume to see its dimensions, type and values." : preview_.c_str());
    ImGui::EndChild();
    const BrowserEntry* selected = model_.selected_entry();
    const bool can_open = selected && selected->kind != EntryKind::folder;
    if (!can_open) ImGui::BeginDisabled();
    if (ImGui::Button("Open")) chosen = model_.chosen_path();
    if (!can_open) ImGui::EndDisabled();
    record_rect(rects, "browser_open");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) ImGui::CloseCurrentPopup();
    if (!chosen.empty()) {
        chosen_kind_ = model_.selected_entry() ? model_.selected_entry()->kind : kind_of_file(chosen);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return chosen;
}

}  // namespace vs::ui
