// The render backend of one process: vs::render over the loaded volume on one RenderCaches.
#pragma once

#include "core/render/renderer.h"
#include "core/scene_file/scene_labels.h"
#include "render_backend.h"
#include "ui/session/volume_facts.h"

namespace vs::server {

class InProcessBackend : public RenderBackend {
public:
    // `labels`: the opening scene's label map, if it names one.
    explicit InProcessBackend(VolumePtr volume, SceneLabelsPtr labels = nullptr);
    const VolumeSummary& volume() const override { return summary_; }
    RenderResult render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) override;
    IdleCompletion complete_cache(const Scene& scene, const CancelToken& cancel) override;
    SliceImage slice(const SliceRequest& request) override;
    ProbeSample probe(glm::dvec3 world) override;
    std::optional<glm::dvec3> pick(const Scene& scene, const PickRequest& request) override;
    FocusMaps focus_maps(const FocusRequest& request) override;
    VolumeDescription describe(UnitsSetting units) override;
    // The process's peak resident memory (`peak_rss_bytes`), for the client's information pane.
    void add_render_stats(nlohmann::json& stats) const override;

private:
    VolumePtr volume_;
    SceneLabelsPtr labels_;  // the label map the last scene named (kept for the next)
    VolumeSummary summary_;
    RenderCaches caches_;
    ui::VolumeFactsCache facts_;  // the explorer's own: the pane shows the same numbers either way
};

// The summary of a whole volume held in this process.
VolumeSummary summarise(const Volume& volume);

}  // namespace vs::server
