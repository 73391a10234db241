// The files bar: open a volume or scene (path field, recent files), save the scene, export the
// image, and the message line where every file error appears.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/explorer.h"
#include "ui/panes.h"
#include "ui/session/geometry_edits.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

// A path field that runs `action` on Enter; returns true when Enter was pressed.
bool path_field(const char* id, const char* hint, std::string& path, float width, const char* tip) {
    ImGui::SetNextItemWidth(width);
    const bool entered = ImGui::InputTextWithHint(id, hint, &path, ImGuiInputTextFlags_EnterReturnsTrue);
    tooltip(tip);
    return entered;
}

}  // namespace

void file_bar(Explorer& ex) {
    FileSession& st = ex.state.files;
    const Message& message = ex.state.message;
    PaneRects& rects = ex.state.rects;
    const ImGuiStyle& style = ImGui::GetStyle();
    const float avail = ImGui::GetContentRegionAvail().x;
    const float button = ImGui::CalcTextSize("Export").x + 2.0f * style.FramePadding.x;
    const float field = std::max((avail - 3.0f * button - ImGui::GetFrameHeight() - 9.0f * style.ItemSpacing.x) / 3.0f, 60.0f);

    if (st.focus_open_field) {
        ImGui::SetKeyboardFocusHere();
        st.focus_open_field = false;
    }
    if (path_field("##open", "volume or scene.vseeds.json (or drop a file here)", st.open_path, field,
                   "A volume (raw with dims in its name, NRRD, NIfTI, MetaImage, DICOM folder, TIFF stack) or a "
                   "scene file. Enter opens it (Ctrl+O)."))
        ex.open_path(st.open_path);
    record_rect(rects, "open_field");
    ImGui::SameLine();
    if (ImGui::Button("Open")) st.open_path.empty() ? ex.show_open_dialog() : ex.open_path(st.open_path);
    record_rect(rects, "open_button");
    tooltip("Open the volume or scene named in the field; with the field empty, browse (Ctrl+O browses).");
    ImGui::SameLine(0.0f, 2.0f);
    if (ImGui::BeginCombo("##recent", nullptr, ImGuiComboFlags_NoPreview)) {
        if (st.recent.empty()) ImGui::TextDisabled("No recent files");
        for (const std::string& f : st.recent)
            if (ImGui::Selectable(f.c_str())) {
                st.open_path = f;
                ex.open_path(f);
            }
        ImGui::EndCombo();
    }
    tooltip("Recently opened files.");

    ImGui::SameLine(0.0f, 4.0f * style.ItemSpacing.x);
    if (path_field("##scene", "scene.vseeds.json", st.scene_path, field,
                   "Scene file to save to (Ctrl+S); Enter saves. Writing is atomic."))
        ex.save();
    record_rect(rects, "scene_field");
    ImGui::SameLine();
    if (ImGui::Button("Save")) ex.save();
    record_rect(rects, "save_button");
    tooltip("Save the complete scene (maps, seeds, camera, settings) to the file named on the left (Ctrl+S).");

    ImGui::SameLine(0.0f, 4.0f * style.ItemSpacing.x);
    if (path_field("##export", "image.png | .exr | .tiff", st.export_path, field,
                   "Image file to export to (Ctrl+E): PNG 8-bit, TIFF 16-bit, EXR float."))
        ex.export_image(st.export_path);
    record_rect(rects, "export_field");
    ImGui::SameLine();
    if (ImGui::Button("Export")) ex.export_image(st.export_path);
    tooltip("Write the rendered image at full resolution to the file named on the left (Ctrl+E).");

    const ImVec2 message_min = ImGui::GetCursorScreenPos();
    if (message.offer_flips && ex.state.volume) {
        constexpr const char* kRects[3] = {"message_flip_lr", "message_flip_ap", "message_flip_si"};
        for (const int pair : {2, 0, 1}) {  // S-I first: the usual fix (slices stored crown down)
            if (ImGui::SmallButton(kFlips[pair].name)) request_flip(ex.state, st, pair);
            record_rect(rects, kRects[pair]);
            tooltip((std::string(kFlips[pair].help) + " Also in the View menu; Ctrl+Z undoes it.").c_str());
            ImGui::SameLine();
        }
    }
    if (message.error)
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", message.text.c_str());
    else
        ImGui::TextDisabled("%s", message.text.c_str());
    if (!message.text.empty()) tooltip(message.text.c_str());
    record_rect(rects, "message", message_min, ImVec2(message_min.x + avail, ImGui::GetItemRectMax().y));
}

}  // namespace vs::ui
