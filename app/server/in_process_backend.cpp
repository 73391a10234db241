// Rendering in the server's own process, on caches that outlive clients.
#include "in_process_backend.h"

namespace vs::server {

VolumeSummary summarise(const Volume& v) { return {v.name(), v.dims(), v.spacing(), v.range(), v.histogram()}; }

InProcessBackend::InProcessBackend(VolumePtr volume, SceneLabelsPtr labels)
    : volume_(std::move(volume)), labels_(std::move(labels)), summary_(summarise(*volume_)) {}

RenderResult InProcessBackend::render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) {
    // A scene naming another label map loads it (a SceneError naming labels.path when it cannot).
    if (!scene.labels.path.empty() && !(labels_ && labels_->loaded_for(scene.labels)))
        labels_ = load_scene_labels(scene, *volume_);
    RenderPolicy policy;
    policy.labels = label_layer(labels_, scene);
    return vs::render(scene, volume_, caches_, cancel, on_level, policy);
}

}  // namespace vs::server
