// The opacity map maker: a curve over the log-scaled histogram with draggable points, linear or
// monotone-cubic interpolation, templates, presets, a log opacity axis, and save/load.
#pragma once

#include <cstdint>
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

// One editor per map it edits; it keeps the selected point, the drag, the axis and the file
// row between frames.
class OpacityMapEditor {
public:
    explicit OpacityMapEditor(std::string id) : id_(std::move(id)) {}

    // Draws inside the current ImGui window at the full available width. `histogram` holds
    // counts in equal bins over `range` (Volume::histogram); it may be empty. Returns true on
    // a change. `format` is how values show and round; the rows keep their place whether a point
    // is selected or not. Records its controls' rects.
    bool draw(OpacityMapSettings& map, ValueRange range, const ValueFormat& format,
              const std::vector<std::uint64_t>& histogram, PaneRects& rects);

private:
    struct Edit;  // one frame's edit of one map
    void plot(Edit& edit, float width, const std::vector<std::uint64_t>& histogram);
    void plot_mouse(Edit& edit, const PlotFrame& frame);
    void point_fields(Edit& edit, float width);
    void source_rows(Edit& edit, float width);
    void file_row(Edit& edit);

    std::string id_;
    int selected_ = -1;
    int dragging_ = -1;
    bool log_axis_ = false;
    std::string path_ = "opacity_map.json";
    std::string status_;
};

}  // namespace vs::ui
