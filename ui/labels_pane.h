// The Labels pane: the loaded label map's labels in a searchable list (visibility, colour,
// opacity, voxel count, show only / show all), the slicer's label display, and opening a label
// map; it also keeps the loaded map in step with the scene's labels.path and volume.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

#include "ui/file_browser.h"
#include "ui/session/explorer_state.h"
#include "ui/session/label_sync.h"

namespace vs::ui {

class LabelsPane {
public:
    // Once a frame, before the panes: the loaded map follows the scene (ui/session/label_sync.h).
    void sync(EditedScene& scene, Message& message) { sync_.sync(scene, message); }
    bool loading() const { return sync_.loading(); }
    // Whether the pane has anything to show (a map named or loaded).
    static bool wanted(const EditedScene& scene) { return !scene.scene.labels.path.empty() || scene.labels; }

    // Draws the pane into the current window; true when the scene changed. `seeds` says which
    // seed the selected label may restrict.
    bool draw(EditedScene& scene, LabelTool& tool, const SeedTool& seeds, PaneRects& rects);

    // File > Open label map...: the file browser in `folder`; draw_browser shows it and, on a
    // choice, sets labels.path (true: the scene changed).
    void browse(const std::string& folder) { browser_.open(folder); }
    bool draw_browser(EditedScene& scene, const std::vector<std::string>& recent, Message& message, PaneRects& rects);

private:
    bool header(EditedScene& scene, PaneRects& rects);
    bool list(EditedScene& scene, LabelTool& tool, PaneRects& rects);
    static bool restrictions(Scene& scene, const LabelTool& tool, const SeedTool& seeds, PaneRects& rects);

    LabelSync sync_;
    ImGuiTextFilter filter_;
    FileBrowser browser_{"Open label map"};
};

}  // namespace vs::ui
