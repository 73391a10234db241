// The colour map maker: a gradient bar with draggable keys, colour pickers, presets, RGB/Oklab
// interpolation and ParaView JSON import/export. Edits plain ColourMapSettings.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "core/volume/volume.h"
#include "ui/session/explorer_state.h"
#include "ui/session/value_format.h"

namespace vs {
struct PlotFrame;
}

namespace vs::ui {

// One editor per map it edits; it keeps the selected key, the drag and the file row between frames.
class ColourMapEditor {
public:
    explicit ColourMapEditor(std::string id) : id_(std::move(id)) {}

    // Draws inside the current ImGui window at the full available width; `range` is the
    // volume's value range, `format` how its values show and round. Its rows keep their place
    // whether a key is selected or not. Records its controls' rects. Returns true on the frame
    // the map changed.
    bool draw(ColourMapSettings& map, ValueRange range, const ValueFormat& format, PaneRects& rects);

private:
    struct Edit;  // one frame's edit of one map
    void bar(Edit& edit, float width);
    void bar_mouse(Edit& edit, const PlotFrame& frame);
    void key_fields(Edit& edit);
    void source_row(Edit& edit, float width);
    void file_row(Edit& edit);

    std::string id_;
    int selected_ = -1;
    int dragging_ = -1;
    std::string path_ = "colour_map.json";
    std::string status_;
};

}  // namespace vs::ui
