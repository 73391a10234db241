// Loading a scene's label map onto its volume's grid on a thread of its own (load_scene_labels),
// so a big atlas never stalls the UI; the map chosen in the Labels pane or restored by an undo.
#pragma once

#include <atomic>
#include <string>
#include <thread>

#include "core/scene_file/scene_labels.h"

namespace vs::ui {

class LabelLoadJob {
public:
    // Starts loading the label map `settings` names onto `scan`'s grid.
    LabelLoadJob(LabelSettings settings, VolumePtr scan);
    ~LabelLoadJob();  // cancels and waits
    LabelLoadJob(const LabelLoadJob&) = delete;
    LabelLoadJob& operator=(const LabelLoadJob&) = delete;

    const LabelSettings& settings() const { return settings_; }
    const VolumePtr& scan() const { return scan_; }
    bool done() const { return done_.load(); }
    // After done(): the labels, or null and error() says why.
    const SceneLabelsPtr& result() const { return result_; }
    const std::string& error() const { return error_; }

private:
    LabelSettings settings_;
    VolumePtr scan_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> done_{false};
    SceneLabelsPtr result_;  // written by the thread before done_, read after
    std::string error_;
    std::thread thread_;
};

}  // namespace vs::ui
