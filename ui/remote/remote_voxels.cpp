// Asking the server once per distinct slice, probe point or pick, and handing the answers out.
#include "remote_voxels.h"

#include <stdexcept>

namespace vs::ui {

RemoteVoxels::RemoteVoxels(std::shared_ptr<RemoteWorker> worker) : worker_(std::move(worker)) {}

void RemoteVoxels::pump() {
    for (RemoteAnswer& a : worker_->take_answers_of({RemoteAnswer::slice, RemoteAnswer::probe, RemoteAnswer::pick,
                                                     RemoteAnswer::facts, RemoteAnswer::focus, RemoteAnswer::surface_pick,
                                                     RemoteAnswer::surface_probe})) {
        if (!a.error.empty() && a.kind != RemoteAnswer::pick && a.kind != RemoteAnswer::facts) continue;
        if (a.kind == RemoteAnswer::slice && slice_asked_ && a.id == slice_asked_->second) {
            slice_came_ = {slice_asked_->first, std::move(a.slice_image)};
            slice_shown_ = false;
        } else if (a.kind == RemoteAnswer::slice) {
            // An older slice than the one asked last: still newer than what is shown.
            if (!slice_came_ || slice_shown_) {
                slice_came_ = {SliceKey{}, std::move(a.slice_image)};
                slice_shown_ = false;
            }
        } else if (a.kind == RemoteAnswer::probe) {
            probe_came_ = a.probe_sample;
        } else if (a.kind == RemoteAnswer::pick && pick_asked_ && a.id == pick_asked_->second) {
            pick_came_ = std::move(a);
        } else if (a.kind == RemoteAnswer::surface_pick && surface_pick_asked_ && a.id == surface_pick_asked_->second) {
            const PickKey key = surface_pick_asked_->first;
            surface_pick_asked_.reset();
            if (a.error.empty() && a.pick_point) {
                surface_probe_asked_ = {key, worker_->ask(RemoteAnswer::surface_probe, server::probe_request_json(*a.pick_point))};
            } else {
                surface_came_ = std::optional<ProbeSample>();  // nothing visible (or an invalid scene)
            }
        } else if (a.kind == RemoteAnswer::surface_probe && surface_probe_asked_ && a.id == surface_probe_asked_->second) {
            surface_probe_asked_.reset();
            surface_came_ = a.error.empty() ? std::optional<ProbeSample>(a.probe_sample) : std::nullopt;
        } else if (a.kind == RemoteAnswer::focus && focus_asked_ && a.id == focus_asked_->second) {
            focus_came_ = {focus_asked_->first, std::move(a.focus_maps)};
            focus_asked_.reset();
        } else if (a.kind == RemoteAnswer::facts && a.id == facts_id_) {
            facts_came_ = std::move(a);
        }
    }
}

std::optional<SliceAnswer> RemoteVoxels::slice(const Volume&, const SlicePlane& plane, int w, int h) {
    pump();
    const SliceKey key{plane, w, h};
    if (slice_came_ && slice_came_->first == key) return SliceAnswer{slice_came_->second, true};
    if (!slice_asked_ || !(slice_asked_->first == key)) slice_asked_ = {key, worker_->ask_slice({plane, w, h})};
    if (!slice_came_ || slice_shown_) return std::nullopt;
    slice_shown_ = true;
    return SliceAnswer{slice_came_->second, false};
}

std::optional<ProbeSample> RemoteVoxels::probe(const Volume&, glm::dvec3 world) {
    pump();
    if (!probe_asked_ || probe_asked_->first != world) probe_asked_ = {world, worker_->ask_probe(world)};
    return probe_came_;
}

std::optional<std::optional<glm::dvec3>> RemoteVoxels::pick_displayed(const Scene&, const VolumePtr&,
                                                                      std::uint64_t scene_version, glm::dvec2 at) {
    pump();
    const PickKey key{at, scene_version};
    if (!pick_asked_ || !(pick_asked_->first == key)) {
        pick_asked_ = {key, worker_->ask_pick({at.x, at.y, true, 0.5, 0.02, 0.5})};
        pick_came_.reset();
    }
    if (!pick_came_) return std::nullopt;
    const RemoteAnswer a = std::move(*pick_came_);
    pick_came_.reset();
    pick_asked_.reset();
    if (!a.error.empty()) throw std::runtime_error(a.error);
    return a.pick_point;
}

std::optional<std::optional<ProbeSample>> RemoteVoxels::surface_probe(ProbeCache& cache, const Scene&, const VolumePtr&,
                                                                      glm::dvec2 at, std::uint64_t version) {
    pump();
    if (at != cache.at || version != cache.version) {
        cache.at = at;
        cache.version = version;
        server::PickRequest r{at.x, at.y, false, 0.5, 0.02, 0.5};
        surface_pick_asked_ = {PickKey{at, version}, worker_->ask(RemoteAnswer::surface_pick, server::pick_request_json(r))};
        surface_probe_asked_.reset();
    }
    return surface_came_;
}

std::optional<FocusMaps> RemoteVoxels::focus_maps(const Volume&, glm::dvec3 position, double radius, int seed_index) {
    const server::FocusRequest r{position, radius, seed_index};
    focus_asked_ = {r, worker_->ask_focus_maps(r)};
    return std::nullopt;
}

std::optional<std::pair<server::FocusRequest, FocusMaps>> RemoteVoxels::take_focus_maps() {
    pump();
    return std::exchange(focus_came_, std::nullopt);
}

void RemoteVoxels::ask_facts() {
    facts_came_.reset();
    facts_id_ = worker_->ask_facts();
}

std::optional<RemoteAnswer> RemoteVoxels::take_facts() {
    pump();
    return std::exchange(facts_came_, std::nullopt);
}

}  // namespace vs::ui
