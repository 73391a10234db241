// Keeps the explorer's loaded label map the one its scene names: after an open, an undo, a new
// label map or a reload of the volume, the map is loaded again in the background
// (LabelLoadJob). No ImGui or GL here.
#pragma once

#include <cstdint>
#include <memory>

#include "ui/session/explorer_state.h"
#include "ui/session/label_load_job.h"

namespace vs::ui {

// Why a connected explorer shows no label map (the Labels pane lists the map's labels with
// statistics measured over the scan's voxels, which only the server holds; no question of the
// protocol brings them yet, and a data-parallel server cannot draw labels at all).
inline constexpr const char* kNoLabelsOverConnection =
    "Label maps are not shown over a connection yet: the Labels pane needs the map's table and per-label "
    "statistics, measured over voxels only the server holds. Explore the volume locally to use one";

class LabelSync {
public:
    // Once a frame: takes a finished load in (its result into scene.labels, or its error into
    // `message`), and starts loading the map scene.labels names when the loaded one is another's
    // or on another scan's grid. A map that failed is not tried again until the settings or the
    // volume change. Without labels.path the loaded map is dropped. Over a volume this process
    // does not hold (a server's) nothing is loaded: the message says why, once per labels.path.
    void sync(EditedScene& scene, Message& message);
    bool loading() const { return bool(job_); }

private:
    std::unique_ptr<LabelLoadJob> job_;
    LabelSettings failed_;  // the settings whose map last failed on the scan failed_scan_
    std::uint64_t failed_scan_ = 0;
    std::string refused_path_;  // the labels.path last refused over a connection
};

}  // namespace vs::ui
