// The load thread: load_scene_volume (and the scene's label map) with a progress callback and
// the job's cancel flag.
#include "volume_load_job.h"

#include <exception>

#include "core/scene/scene_validation.h"
#include "core/scene_file/scene_volume.h"
#include "core/volume/value_stats.h"
#include "core/util/memory_budget.h"

namespace vs::ui {

VolumeLoadJob::VolumeLoadJob(Scene scene, std::string label) : label_(std::move(label)) {
    thread_ = std::thread([this, s = std::move(scene)]() mutable {
        try {
            LoadOptions options;
            options.progress = [this](double f) { progress_.store(f); };
            options.cancel = &cancel_;
            VolumePtr volume = load_scene_volume(s, options);
            // The scene's label map comes with it; one that fails is loaded again, and its error
            // shown, by the Labels pane (ui/labels_pane.h), so the volume still opens.
            SceneLabelsPtr labels;
            try {
                labels = load_scene_labels(s, *volume, options);
            } catch (const SceneError&) {
            }
            // The maps pane's histogram and the statistics' (maps on open, the information
            // pane), counted here: on a big volume each takes most of a second, which the UI
            // thread would otherwise spend in the frame the volume arrives.
            volume->histogram(256);
            volume->histogram(kStatsBins);
            if (!cancel_.load()) result_ = LoadedScene{std::move(s), std::move(volume), std::move(labels)};
            else error_ = "Loading " + label_ + " was cancelled.";
        } catch (const std::exception& e) {
            error_ = cancel_.load() ? "Loading " + label_ + " was cancelled." : error_message(e);
        }
        done_.store(true);
    });
}

VolumeLoadJob::~VolumeLoadJob() {
    cancel_.store(true);
    thread_.join();
}

}  // namespace vs::ui
