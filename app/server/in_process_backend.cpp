// Rendering in the server's own process, on caches that outlive clients.
#include "in_process_backend.h"

#include "core/render/cache_completion.h"
#include "core/render/picking.h"
#include "core/util/memory_budget.h"
#include "volume_description.h"

namespace vs::server {

VolumeSummary summarise(const Volume& v) { return {v.name(), v.dims(), v.spacing(), v.range(), v.histogram()}; }

InProcessBackend::InProcessBackend(VolumePtr volume, SceneLabelsPtr labels)
    : volume_(std::move(volume)), labels_(std::move(labels)), summary_(summarise(*volume_)) {}

RenderResult InProcessBackend::render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) {
    // A scene naming another label map loads it (a SceneError naming labels.path when it cannot).
    if (!scene.labels.path.empty() && !(labels_ && labels_->loaded_for(scene.labels)))
        labels_ = load_scene_labels(scene, *volume_);
    return vs::render(scene, volume_, caches_, cancel, on_level, label_policy(labels_, scene));
}

IdleCompletion InProcessBackend::complete_cache(const Scene& scene, const CancelToken& cancel) {
    // The label map the render drew: the cache's key holds it.
    const CompletionStats done = complete_sample_cache(scene, volume_, caches_, cancel, label_policy(labels_, scene));
    return {done.completed, done.ms, done.samples, caches_.sample_cache_bytes()};
}

void InProcessBackend::add_render_stats(nlohmann::json& stats) const { stats["peak_rss_bytes"] = peak_rss_bytes(); }

SliceImage InProcessBackend::slice(const SliceRequest& r) { return sample_slice(*volume_, r.plane, r.width, r.height); }

ProbeSample InProcessBackend::probe(glm::dvec3 world) { return probe_voxel(*volume_, world); }

std::optional<glm::dvec3> InProcessBackend::pick(const Scene& scene, const PickRequest& r) {
    const std::shared_ptr<const LabelLayer> labels = label_layer(labels_, scene);
    return r.displayed ? pick_displayed_surface(scene, volume_, r.x, r.y, r.fraction, r.min_alpha, labels.get())
                       : pick_surface(scene, volume_, r.x, r.y, r.threshold, labels.get());
}

FocusMaps InProcessBackend::focus_maps(const FocusRequest& r) {
    return seed_focus_maps(*volume_, r.position, r.radius, r.seed_index);
}

VolumeDescription InProcessBackend::describe(UnitsSetting units) { return describe_volume(*volume_, facts_.of(*volume_, units)); }

}  // namespace vs::server
