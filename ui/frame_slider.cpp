// The frame slider: which 3-D volume of a 4-D file is open (scene key volume.frame).
#include "frame_slider.h"

#include <string>

#include <imgui.h>

#include "ui/panes.h"
#include "ui/widgets.h"

namespace vs::ui {

void frame_slider(const EditedScene& st, FileSession& files, PaneRects& rects) {
    const int frames = st.volume ? st.volume->frame_count() : 1;
    if (frames <= 1) return;
    // The dragged value lives in ImGui's storage, so the slider follows the cursor while the
    // open frame stays what was read.
    ImGuiStorage* storage = ImGui::GetStateStorage();
    const ImGuiID dragged = ImGui::GetID("##frame_dragged");
    int frame = storage->GetInt(dragged, st.scene.volume.frame);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
    ImGui::SliderInt("##frame", &frame, 0, frames - 1);
    record_rect(rects, "frame_slider");  // the slider alone, without its label
    if (ImGui::IsItemDeactivatedAfterEdit() && frame != st.scene.volume.frame) {
        VolumeSettings v = st.scene.volume;
        v.frame = frame;
        files.requested_volume = VolumeRequest{std::move(v), "frame " + std::to_string(frame)};
    }
    storage->SetInt(dragged, ImGui::IsItemActive()   ? frame
                             : files.requested_volume ? files.requested_volume->volume.frame
                                                   : st.scene.volume.frame);
    tooltip(("The file holds " + std::to_string(frames) + " volumes along its fourth axis (time frames or "
             "components); release the slider to read another (scene key volume.frame).").c_str());
    ImGui::SameLine();
    ImGui::TextUnformatted("frame");
}

}  // namespace vs::ui
