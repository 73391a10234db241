// The explorer's panes, one function each, and the layout that places them in the window.
#pragma once

#include <imgui.h>

#include "core/scene/scene.h"
#include "ui/colour_map_editor.h"
#include "ui/opacity_map_editor.h"
#include "ui/session/explorer_state.h"
#include "ui/session/pane_sizes.h"

namespace vs::ui {

class Explorer;
class ImageTexture;
class SliceDisplay;

struct PaneRect {
    ImVec2 pos, size;
};

struct Layout {
    PaneRect files, controls, slicer, render, maps;
    PaneRect labels;  // beside the maps when a label map is open; empty otherwise
};

// Files bar across the top, controls on the left, slicer and render view side by side, the map
// makers under them; the splitters' fractions (ui/splitter.h) of the window, kept above minimum
// sizes. `line` is one ImGui frame height with spacing.
// With `labels`, the Labels pane takes the right part of the maps' strip.
Layout layout_panes(ImVec2 display, float line, const PaneSizes& sizes, bool labels = false);

// How long after the last drag or wheel step the slicer waits before sampling at full resolution.
inline constexpr double kSlicerSettleSeconds = 0.15;

// Each pane draws into the current window and takes the concept structs it reads or edits
// (ui/session/explorer_state.h); those editing the scene return true on a change. The file bar
// and the menu act through the Explorer's file and undo actions.
void file_bar(Explorer& explorer);
void menu_bar(Explorer& explorer);
// `link`: where the pictures come from (a render server's ranks' memory goes in the information).
bool controls_pane(EditedScene& scene, SeedTool& seeds, const LabelTool& labels, ViewToggles& view, FileSession& files,
                   Message& message, PaneRects& rects, const WorkerLink& link);
// The seeds, each with a swatch of its own maps' colour (click: edit them in the Maps panel), and
// for the selected one its radius and the Own maps / Use global maps toggle.
bool seed_list(Scene& scene, const Volume& volume, VoxelSource& voxels, SeedTool& seeds, PaneRects& rects);
bool slicer_view(EditedScene& scene, SeedTool& seeds, LabelTool& labels, SlicerState& slicer, Message& message, PaneRects& rects,
                 SliceDisplay& display, double now);
bool render_view(EditedScene& scene, SeedTool& seeds, SlicerState& slicer, ViewToggles& toggles, RenderStatus& render,
                 Message& message, PaneRects& rects, const ImageTexture& texture);

// The colour and opacity map makers side by side, under a selector of whose maps they edit
// (the global ones or a seed's own, ui/session/seed_maps.h); owns their state (the keys selected
// and dragged, the file rows) between frames, and starts it afresh when the target changes.
class MapsPane {
public:
    bool draw(Scene& scene, const Volume& volume, SeedTool& seeds, PaneRects& rects);

private:
    ColourMapEditor colour_{"colour"};
    OpacityMapEditor opacity_{"opacity"};
    int target_ = -1;  // whose maps the editors' state belongs to
};

// Records the last item's rectangle (or [min, max]) under `name`.
void record_rect(PaneRects& rects, const char* name);
void record_rect(PaneRects& rects, const char* name, ImVec2 min, ImVec2 max);

// The colour map as a gradient bar and the opacity map as a curve, in [min, max] (Show Mapping
// over the render view, and the read-only maps).
void draw_map_preview(ImDrawList* draw, ImVec2 min, ImVec2 max, const Scene& scene, const ValueRange& range);

}  // namespace vs::ui
