// The explorer's questions about voxels answered by the render server, through the remote
// worker's questions: each is asked once per distinct request and its answer kept for the
// callers, who ask again each frame until it comes (ui/session/voxel_source.h).
#pragma once

#include <memory>
#include <optional>

#include "ui/remote/remote_worker.h"
#include "ui/session/voxel_source.h"

namespace vs::ui {

class RemoteVoxels : public VoxelSource {
public:
    explicit RemoteVoxels(std::shared_ptr<RemoteWorker> worker);

    std::optional<SliceAnswer> slice(const Volume& volume, const SlicePlane& plane, int w, int h) override;
    std::optional<ProbeSample> probe(const Volume& volume, glm::dvec3 world) override;
    // A pick the server refused (an invalid scene) throws its message.
    std::optional<std::optional<glm::dvec3>> pick_displayed(const Scene& scene, const VolumePtr& volume,
                                                             std::uint64_t scene_version, glm::dvec2 at) override;
    // A pick ("first" surface) then a probe at its point; the newest result meanwhile.
    std::optional<std::optional<ProbeSample>> surface_probe(ProbeCache& cache, const Scene& scene, const VolumePtr& volume,
                                                             glm::dvec2 at, std::uint64_t scene_version) override;
    // Asks the server: nullopt now, and the answer from take_focus_maps() once it came.
    std::optional<FocusMaps> focus_maps(const Volume& volume, glm::dvec3 position, double radius, int seed_index) override;
    // The focus maps asked for last, once they came, with what they were asked for.
    std::optional<std::pair<server::FocusRequest, FocusMaps>> take_focus_maps();
    // Focus maps were asked for and have not been taken yet.
    bool focus_pending() const { return focus_asked_ || focus_came_; }

    // The facts answer, once it came (the explorer asks for it when it connects).
    void ask_facts();
    std::optional<RemoteAnswer> take_facts();

private:
    struct SliceKey {
        SlicePlane plane;
        int w = 0, h = 0;
        bool operator==(const SliceKey& o) const {
            return plane.centre == o.plane.centre && plane.normal == o.plane.normal && plane.u == o.plane.u &&
                   plane.v == o.plane.v && plane.height == o.plane.height && w == o.w && h == o.h;
        }
    };
    struct PickKey {
        glm::dvec2 at{0.0};
        std::uint64_t version = 0;
        bool operator==(const PickKey&) const = default;
    };
    // Files what the worker has answered under the question it answers.
    void pump();

    std::shared_ptr<RemoteWorker> worker_;
    std::optional<std::pair<SliceKey, std::uint64_t>> slice_asked_;  // the newest slice asked, its id
    std::optional<std::pair<SliceKey, SliceImage>> slice_came_;      // the newest slice answered
    bool slice_shown_ = false;                                       // slice_came_ was handed out
    std::optional<std::pair<glm::dvec3, std::uint64_t>> probe_asked_;
    std::optional<ProbeSample> probe_came_;
    std::optional<std::pair<PickKey, std::uint64_t>> pick_asked_;
    std::optional<RemoteAnswer> pick_came_;  // the answer to pick_asked_
    std::optional<std::pair<PickKey, std::uint64_t>> surface_pick_asked_, surface_probe_asked_;
    std::optional<std::optional<ProbeSample>> surface_came_;  // the newest hover probe's result
    std::optional<std::pair<server::FocusRequest, std::uint64_t>> focus_asked_;
    std::optional<std::pair<server::FocusRequest, FocusMaps>> focus_came_;
    std::uint64_t facts_id_ = 0;
    std::optional<RemoteAnswer> facts_came_;
};

}  // namespace vs::ui
