// Rank 0 hands each scene to the other ranks and renders in step with them; the others loop over what it hands out.
#include "mpi_backend.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "app/mpi/lockstep_render.h"
#include "app/mpi/rank_work.h"
#include "app/rank_labels.h"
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

MpiBackend::MpiBackend(MpiRanks& ranks, const ServerComms& comms, VolumePtr volume, VolumeSummary summary,
                       SceneLabelsPtr labels)
    : ranks_(ranks), comms_(comms), volume_(std::move(volume)), summary_(std::move(summary)), labels_(std::move(labels)) {}

MpiBackend::~MpiBackend() { send_work(comms_.work, {WorkTag::stop, {}}); }

RenderResult MpiBackend::render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) {
    const auto start = std::chrono::steady_clock::now();
    send_work(comms_.work, {WorkTag::render, scene_to_json(scene).dump()});
    const double handout_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    labels_ = load_labels_on_ranks(scene, *volume_, ranks_, false, labels_);
    InStepResult r = render_in_step(ranks_, comms_.cancel, scene, volume_, caches_, cancel, on_level, nullptr,
                                    label_policy(labels_, scene));
    rank_stats_ = std::move(r.rank_stats);
    rank_stats_["handout_ms"] = handout_ms;  // the scene handed to the ranks: the timing's own stage
    return std::move(r.result);
}

void MpiBackend::add_render_stats(nlohmann::json& stats) const { stats.update(rank_stats_); }

void serve_rank_renders(MpiRanks& ranks, const ServerComms& comms, const VolumePtr& volume, const std::string& base_dir,
                        SceneLabelsPtr labels) {
    RenderCaches caches;
    // `labels` is kept while the scenes name that map.
    const CancelToken unused;  // only rank 0's token is read; the others' comes by the relay
    for (;;) {
        const Work work = wait_for_work(comms.work);
        if (work.tag == WorkTag::stop) return;
        Scene scene;
        std::exception_ptr unreadable;
        try {
            scene = scene_from_json(nlohmann::json::parse(work.text), base_dir);
        } catch (...) {
            unreadable = std::current_exception();
        }
        try {
            labels = load_labels_on_ranks(scene, *volume, ranks, false, labels, unreadable);
            render_in_step(ranks, comms.cancel, scene, volume, caches, unused, {}, nullptr, label_policy(labels, scene));
        } catch (const RenderCancelled&) {
        } catch (const RankFailure&) {
            // agreed (a label map that cannot be read too): rank 0 reports it to its client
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
