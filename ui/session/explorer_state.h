// The explorer's UI-thread state by concept: the edited scene, seeds, slicer, view toggles, the
// file session, the render status, the message line and where things were drawn. Each pane takes
// only the concept structs it reads or edits; ExplorerState composes them.
#pragma once

#include <array>
#include <optional>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/render/renderer.h"
#include "core/scene/scene.h"
#include "core/scene_file/scene_labels.h"
#include "core/view/data_probe.h"
#include "core/view/slice.h"
#include "core/volume/volume.h"
#include "ui/session/seed_edits.h"
#include "ui/session/slicer_look.h"
#include "ui/session/volume_facts.h"
#include "ui/session/voxel_source.h"
#include "ui/session/worker.h"

namespace vs::ui {

// The scene being edited, the volume it names, the camera it opened with (for "Reset view"),
// whether this frame changed it, and the facts about its volume the panes show.
struct EditedScene {
    Scene scene;               // the editable scene
    VolumePtr volume;          // the volume scene.volume names; null until one is open
    CameraSettings opened_camera;
    bool edited = false;       // a pane changed the scene this frame
    VolumeFactsCache facts;
    SceneLabelsPtr labels;     // the label map scene.labels names, on volume's grid; null: none loaded
    // Answers questions about the voxels: the local volume, or the server holding it.
    std::shared_ptr<VoxelSource> voxels = std::make_shared<LocalVoxels>();

    void edit() { edited = true; }
};

struct SlicerState {
    SlicePlane plane;
    bool placed = false;          // false: re-frame from the camera on the next frame
    bool resample = true;         // the plane, volume or view size changed
    bool maps_changed = true;     // re-tabulate the colour map LUT (set by every scene edit)
    double last_motion = -1e9;    // time of the last drag or wheel step (seconds)
    int sampled_w = 0, sampled_h = 0;
    int grab_seed = -1;           // the seed whose handle the current press holds
    int grab_part = 0;            // 1: its marker (move), 2: its circle (radius); 0: the plane
    SlicerLook look;              // orientation, greyscale window or colour map
    // The label layer (ui/session/label_overlay.h): the labels under the sampled slice's pixels,
    // for the map `label_map`, and the look and selection its pixels were last made with.
    std::vector<std::uint16_t> label_values;
    SceneLabelsPtr label_map;
    std::optional<LabelSettings> label_look;
    int label_selected = -1;
    std::optional<SlicerOrientation> highlighted;  // the orientation button lit: the plane shown
};

// The label the Labels pane, the slicer's Ctrl+click and the information pane share.
struct LabelTool {
    int selected = -1;        // a label value; -1: none
    bool scroll_to = false;   // the Labels pane brings the selected label into view once
};

// What the views draw over the images, and the requests keys and menus make of the render view.
struct ViewToggles {
    bool show_mapping = false;
    bool show_slice_plane = true;       // the slicer's plane drawn in the render view
    bool frame_seed_requested = false;  // F: centre the render view on the selected seed
    bool show_help = false;             // the keyboard and mouse help overlay (F1)
};

// The open file read again with other volume settings (another frame of a 4-D file, a corrected
// spacing, origin or orientation): only the data is swapped when it arrives.
struct VolumeRequest {
    VolumeSettings volume;
    std::string label;  // "frame 3", "orientation LPI"
};

// The files the session reads and writes, what the file fields hold, and the dialogs over them.
struct FileSession {
    std::vector<std::string> recent;
    std::string open_path, scene_path, export_path;
    // scene_path is the user's own session: Save may overwrite it. False for a shipped example
    // or a file that cannot be written, where Save asks for a new name instead.
    bool scene_path_owned = false;
    std::string opened_scene;      // the scene file the session came from (empty: none)
    std::string opened_path;       // the volume or scene file shown (empty: the built-in phantom)
    bool focus_open_field = false;
    bool save_as_open = false;     // the Save As dialog is asked for
    std::string save_as_path;      // its proposed file
    bool keep_maps = false;        // a newly opened volume keeps the current maps (when they suit it)
    std::optional<VolumeRequest> requested_volume;  // the frame slider or the information pane asks
};

// The render probe's last answer, recomputed only when the point, the published scene or the
// volume changes (a pick walks the rays).

// A pick in the render view waiting for its answer: plant a seed there, or move the selected one.
struct PendingPick {
    glm::dvec2 at{0.0};
    bool plant = false;
};

// What is published to the render worker and what the render view shows: the newest finished
// render's stats, or why it failed.
struct RenderStatus {
    bool live = true;          // publish every edit; otherwise only on Render
    bool render_requested = false;
    bool rendering = false;
    RenderStats stats;
    bool has_stats = false;
    // The shown image's cache was completed while idle (its size then is completed_bytes).
    bool cache_completed = false;
    std::size_t completed_bytes = 0;
    std::string render_error;
    std::uint64_t published_version = 0, shown_version = 0;
    // The label map the last published scene was drawn with: a map that finishes loading after
    // the scene's edit is a reason to render again.
    SceneLabelsPtr published_labels;
    bool stale = false;        // edits not yet published (Live off)
    // The camera is being dragged: its renders then skip the sample cache (RenderPolicy; a fill
    // samples every ray to its end, many times the work of an early-terminating, space-skipping
    // render) and the release publishes once more with the cache, so edits after it re-composite.
    bool camera_dragging = false;
    ProbeCache probe;
    std::optional<PendingPick> pick;  // a ctrl-click or ctrl-drag's pick not answered yet
    WorkerLink link;                  // where the pictures come from (a server: its round trip)
    // Display: the texture uploads of the dirty rectangles of `display_version` so far, summed
    // (the explorer's own cheap timer around glTexSubImage2D, which copies them into GL).
    double display_ms = 0.0;
    std::uint64_t display_version = 0;
};

// The message line under the file fields; with `offer_flips` it leads with the orientation
// flips (a file that states no orientation was just opened). Any new message drops them.
struct Message {
    std::string text;
    bool error = false;
    bool offer_flips = false;

    void say(std::string t, bool is_error) { *this = {std::move(t), is_error}; }
};

// Where the views and fields were drawn this frame (x0, y0, x1, y1 in window coordinates), for
// the state dump that tests place their replayed clicks by.
using PaneRects = std::map<std::string, std::array<float, 4>>;

// The whole state: the edited scene with each concept beside it.
struct ExplorerState : EditedScene {
    SeedTool seeds;            // the selected seed and the radius of new ones
    LabelTool label_tool;
    SlicerState slicer;
    ViewToggles view;
    FileSession files;
    RenderStatus render;
    Message message;
    PaneRects rects;

    void say(std::string text, bool is_error) { message.say(std::move(text), is_error); }
};

}  // namespace vs::ui
