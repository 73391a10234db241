// Rank 0 hands each scene and question to the other ranks and renders or answers in step with them; the others loop over what it hands out.
#include "mpi_backend.h"

#include <stdexcept>
#include <string>

#include "app/mpi/lockstep_completion.h"
#include "app/mpi/lockstep_render.h"
#include "app/mpi/rank_work.h"
#include "app/rank_labels.h"
#include "core/scene_file/scene_json.h"
#include "core/util/elapsed.h"
#include "core/volume/value_stats.h"
#include "volume_description.h"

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
                       std::string base_dir, SceneLabelsPtr labels)
    : ranks_(ranks), comms_(comms), volume_(std::move(volume)), summary_(std::move(summary)), labels_(std::move(labels)),
      base_dir_(std::move(base_dir)) {}

MpiBackend::~MpiBackend() { send_work(comms_.work, {WorkTag::stop, {}}); }

RenderResult MpiBackend::render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) {
    const auto start = SteadyClock::now();
    send_work(comms_.work, {WorkTag::render, scene_to_json(scene).dump()});
    const double handout_ms = ms_since(start);
    labels_ = load_labels_on_ranks(scene, *volume_, ranks_, false, labels_);
    InStepResult r = render_in_step(ranks_, comms_.cancel, scene, volume_, caches_, cancel, on_level, nullptr,
                                    label_policy(labels_, scene));
    rank_stats_ = std::move(r.rank_stats);
    rank_stats_["handout_ms"] = handout_ms;  // the scene handed to the ranks: the timing's own stage
    return std::move(r.result);
}

void MpiBackend::add_render_stats(nlohmann::json& stats) const { stats.update(rank_stats_); }

IdleCompletion MpiBackend::complete_cache(const Scene& scene, const CancelToken& cancel) {
    send_work(comms_.work, {WorkTag::complete, scene_to_json(scene).dump()});
    const RanksCompletion done =
        complete_in_step(ranks_, comms_.cancel, scene, volume_, caches_, cancel, false, label_policy(labels_, scene));
    return {done.completed, done.ms, done.samples, done.cache_bytes};
}

namespace {

// A rank's part of rank 0's complete_cache, on the caches its renders keep.
void complete_rank_cache(MpiRanks& ranks, const ServerComms& comms, const VolumePtr& volume, RenderCaches& caches,
                         const std::string& scene_text, const std::string& base_dir, const SceneLabelsPtr& labels) {
    const CancelToken unused;  // only rank 0's token is read; the others' comes by the relay
    Scene scene;
    bool unreadable = false;
    try {
        scene = scene_from_json(nlohmann::json::parse(scene_text), base_dir);
    } catch (const std::exception&) {
        unreadable = true;  // still takes part, so the ranks stay in step
    }
    complete_in_step(ranks, comms.cancel, scene, volume, caches, unused, unreadable, label_policy(labels, scene));
}

}  // namespace

void serve_rank_renders(MpiRanks& ranks, const ServerComms& comms, const VolumePtr& volume, const std::string& base_dir,
                        SceneLabelsPtr labels) {
    RenderCaches caches;
    // `labels` is kept while the scenes name that map.
    const CancelToken unused;  // only rank 0's token is read; the others' comes by the relay
    for (;;) {
        const Work work = wait_for_work(comms.work);
        if (work.tag == WorkTag::stop) return;
        if (work.tag == WorkTag::question) {
            try {
                answer_in_step(ranks, comms.work, volume, base_dir, work.text);
            } catch (const std::exception&) {
                // agreed by every rank: rank 0 answers its client with the error
            }
            continue;
        }
        if (work.tag == WorkTag::complete) {
            complete_rank_cache(ranks, comms, volume, caches, work.text, base_dir, labels);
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
            labels = load_labels_on_ranks(scene, *volume, ranks, false, labels, unreadable);
            render_in_step(ranks, comms.cancel, scene, volume, caches, unused, {}, nullptr, label_policy(labels, scene));
        } catch (const RenderCancelled&) {
        } catch (const RankFailure&) {
            // agreed (a label map that cannot be read too): rank 0 reports it to its client
        }
    }
}

RankAnswer MpiBackend::ask(const std::string& question) {
    send_work(comms_.work, {WorkTag::question, question});
    return answer_in_step(ranks_, comms_.work, volume_, base_dir_, question);
}

SliceImage MpiBackend::slice(const SliceRequest& r) { return ask(slice_question(r)).slice; }
ProbeSample MpiBackend::probe(glm::dvec3 world) { return ask(probe_question(world)).probe; }
std::optional<glm::dvec3> MpiBackend::pick(const Scene& scene, const PickRequest& r) {
    return ask(pick_question(scene, r)).pick;
}
FocusMaps MpiBackend::focus_maps(const FocusRequest& r) { return ask(focus_question(r)).focus; }

VolumeDescription MpiBackend::describe(UnitsSetting units) {
    const Volume& mine = *volume_;
    if (!whole_) {
        // The header is every rank's alike; the fine histogram is the sum of the ranks' owned
        // voxels' (as the one-process histogram counts them, exactly).
        std::vector<std::uint64_t> fine = ask(fine_histogram_question()).fine_histogram;
        const VolumePart* part = mine.part() ? &*mine.part() : nullptr;
        auto whole = Volume::described(summary_.dims, mine.spacing(), mine.source_type(), mine.name(), mine.range(),
                                       {{kStatsBins, std::move(fine)}, {int(summary_.histogram.size()), summary_.histogram}});
        whole->set_physical_space(part ? part->whole_space : mine.physical_space());
        whole->set_modality(mine.modality());
        whole->set_value_calibration(mine.value_calibration());
        whole->set_frame_count(mine.frame_count());
        whole_ = std::move(whole);
    }
    ui::VolumeFacts facts = facts_.of(*whole_, units);
    // The voxels at their own width, of the whole grid (a described volume holds none).
    facts.bytes = std::uint64_t(whole_->voxel_count()) * storage_type_size(mine.voxels().type());
    return describe_volume(*whole_, facts);
}

}  // namespace vs::server
