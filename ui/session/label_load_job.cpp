// The label load thread: load_scene_labels with the job's cancel flag.
#include "label_load_job.h"

#include <exception>

namespace vs::ui {

LabelLoadJob::LabelLoadJob(LabelSettings settings, VolumePtr scan)
    : settings_(std::move(settings)), scan_(std::move(scan)) {
    thread_ = std::thread([this] {
        try {
            Scene scene;
            scene.labels = settings_;
            LoadOptions options;
            options.cancel = &cancel_;
            result_ = load_scene_labels(scene, *scan_, options);
        } catch (const std::exception& e) {
            error_ = e.what();
        }
        done_.store(true);
    });
}

LabelLoadJob::~LabelLoadJob() {
    cancel_.store(true);
    thread_.join();
}

}  // namespace vs::ui
