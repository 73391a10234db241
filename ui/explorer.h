// The explorer: owns the UI state, the render worker, the load job and the view textures, and
// runs one UI frame of panes at a time. Needs a current GL context and an ImGui frame.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "ui/image_texture.h"
#include "ui/panes.h"
#include "ui/session/explorer_state.h"
#include "ui/session/render_worker.h"
#include "ui/session/volume_load_job.h"
#include "ui/slice_display.h"

namespace vs::ui {

struct ExplorerOptions {
    std::string open;         // a volume or a scene file; empty: the built-in head phantom
    int render_size = 384;    // image side for scenes the explorer makes (files keep theirs)
    bool remember_recent = true;  // keep the recent-files list in the user's config folder
};

class Explorer {
public:
    explicit Explorer(const ExplorerOptions& options);
    ~Explorer();

    // Draws every pane for one frame; `now` in seconds.
    void frame(double now);

    // File actions (menus, keys, drag and drop and the replay all come through these).
    void open_path(const std::string& path);
    void save_scene(const std::string& path);
    void export_image(const std::string& path);
    void cancel_load();

    // No render queued or running, no load running, the slicer at full resolution.
    bool idle(double now) const;
    bool rendering() const { return worker_.busy(); }
    // Seeds, the last message, the render status and the whole scene, for tests and tools.
    nlohmann::json state_json() const;

    ExplorerState state;

private:
    void poll_load();
    void load_default_volume();
    void poll_render();
    void publish();
    void sync_cut_normal();
    void shortcuts();
    void load_progress_window();

    ExplorerOptions options_;
    Scene initial_;                // for "reset view"
    RenderWorker worker_;
    std::unique_ptr<VolumeLoadJob> load_;
    bool load_is_scene_file_ = false;
    std::string load_path_;
    ImageTexture render_texture_;
    std::shared_ptr<const Image> shown_image_;  // the pixels the texture holds (for export)
    SliceDisplay slice_display_;
    MapsPane maps_pane_;
};

}  // namespace vs::ui
