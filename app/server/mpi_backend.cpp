// Rank 0 hands each scene to the other ranks and renders in step with them; the others loop over what it hands out.
#include "mpi_backend.h"

#include <stdexcept>
#include <string>

#include "app/mpi/lockstep_completion.h"
#include "app/mpi/lockstep_render.h"
#include "app/mpi/rank_work.h"
#include "core/scene_file/scene_json.h"

namespace vs::server {

ServerComms::ServerComms(MPI_Comm world) {
    MPI_Comm_dup(world, &work);
    MPI_Comm_dup(world, &cancel);
}

ServerComms::~ServerComms() {
    MPI_Comm_free(&cancel);
    MPI_Comm_free(&work);
}

VolumeSummary summarise_ranks(MpiRanks& ranks, const Volume& volume) {
    const glm::ivec3 dims = volume.part() ? volume.part()->whole_dims : volume.dims();
    return {volume.name(), dims, volume.spacing(), volume.range(), ranks.whole_histogram(volume, 256)};
}

MpiBackend::MpiBackend(MpiRanks& ranks, const ServerComms& comms, VolumePtr volume, VolumeSummary summary)
    : ranks_(ranks), comms_(comms), volume_(std::move(volume)), summary_(std::move(summary)) {}

MpiBackend::~MpiBackend() { send_work(comms_.work, {WorkTag::stop, {}}); }

RenderResult MpiBackend::render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) {
    send_work(comms_.work, {WorkTag::render, scene_to_json(scene).dump()});
    InStepResult r = render_in_step(ranks_, comms_.cancel, scene, volume_, caches_, cancel, on_level);
    rank_stats_ = std::move(r.rank_stats);
    return std::move(r.result);
}

void MpiBackend::add_render_stats(nlohmann::json& stats) const { stats.update(rank_stats_); }

IdleCompletion MpiBackend::complete_cache(const Scene& scene, const CancelToken& cancel) {
    send_work(comms_.work, {WorkTag::complete, scene_to_json(scene).dump()});
    const RanksCompletion done = complete_in_step(ranks_, comms_.cancel, scene, volume_, caches_, cancel);
    return {done.completed, done.ms, done.samples, done.cache_bytes};
}

namespace {

// A rank's part of rank 0's complete_cache, on the caches its renders keep.
void complete_rank_cache(MpiRanks& ranks, const ServerComms& comms, const VolumePtr& volume, RenderCaches& caches,
                         const std::string& scene_text, const std::string& base_dir) {
    const CancelToken unused;  // only rank 0's token is read; the others' comes by the relay
    Scene scene;
    bool unreadable = false;
    try {
        scene = scene_from_json(nlohmann::json::parse(scene_text), base_dir);
    } catch (const std::exception&) {
        unreadable = true;  // still takes part, so the ranks stay in step
    }
    complete_in_step(ranks, comms.cancel, scene, volume, caches, unused, unreadable);
}

}  // namespace

void serve_rank_renders(MpiRanks& ranks, const ServerComms& comms, const VolumePtr& volume, const std::string& base_dir) {
    RenderCaches caches;
    const CancelToken unused;  // only rank 0's token is read; the others' comes by the relay
    for (;;) {
        const Work work = wait_for_work(comms.work);
        if (work.tag == WorkTag::stop) return;
        if (work.tag == WorkTag::complete) {
            complete_rank_cache(ranks, comms, volume, caches, work.text, base_dir);
            continue;
        }
        Scene scene;
        std::exception_ptr unreadable;
        try {
            scene = scene_from_json(nlohmann::json::parse(work.text), base_dir);
        } catch (...) {
            unreadable = std::current_exception();
        }
        try {
            render_in_step(ranks, comms.cancel, scene, volume, caches, unused, {}, unreadable);
        } catch (const RenderCancelled&) {
        } catch (const RankFailure&) {
            // agreed: rank 0 reports it to its client
        }
    }
}

namespace {
[[noreturn]] void refuse(const char* what) {
    throw std::runtime_error(std::string("a data-parallel server does not answer ") + what +
                             " yet: every rank holds only its box of the volume");
}
}  // namespace

SliceImage MpiBackend::slice(const SliceRequest&) { refuse("slice questions"); }
ProbeSample MpiBackend::probe(glm::dvec3) { refuse("probe questions"); }
std::optional<glm::dvec3> MpiBackend::pick(const Scene&, const PickRequest&) { refuse("pick questions"); }
FocusMaps MpiBackend::focus_maps(const FocusRequest&) { refuse("focus map questions"); }
VolumeDescription MpiBackend::describe(UnitsSetting) { refuse("volume_facts questions"); }

}  // namespace vs::server
