// Loading a scene's volume on a thread of its own, with progress and cancellation, so a long
// load never stalls the UI.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <thread>

#include "core/scene_file/scene_volume.h"

namespace vs::ui {

class VolumeLoadJob {
public:
    // Starts loading the volume `scene` names; `label` says what is loading (a file name).
    VolumeLoadJob(Scene scene, std::string label);
    ~VolumeLoadJob();  // cancels and waits
    VolumeLoadJob(const VolumeLoadJob&) = delete;
    VolumeLoadJob& operator=(const VolumeLoadJob&) = delete;

    const std::string& label() const { return label_; }
    double progress() const { return progress_.load(); }
    bool done() const { return done_.load(); }
    void cancel() { cancel_.store(true); }
    bool cancelled() const { return cancel_.load(); }

    // After done(): the scene with its volume, or nullopt and error() says why.
    std::optional<LoadedScene>& result() { return result_; }
    const std::string& error() const { return error_; }

private:
    std::string label_;
    std::atomic<double> progress_{0.0};
    std::atomic<bool> cancel_{false};
    std::atomic<bool> done_{false};
    std::optional<LoadedScene> result_;  // written by the thread before done_, read after
    std::string error_;
    std::thread thread_;
};

}  // namespace vs::ui
