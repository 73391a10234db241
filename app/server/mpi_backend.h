// The render server under mpirun: rank 0 serves the client with an MpiBackend, every other rank renders its part of whatever rank 0 hands out and answers its share of the questions (built only where MPI is found).
#pragma once

#include <mpi.h>

#include "app/mpi/mpi_ranks.h"
#include "core/render/renderer.h"
#include "core/scene_file/scene_labels.h"
#include "mpi_questions.h"
#include "open_scene.h"
#include "render_backend.h"
#include "ui/session/volume_facts.h"

namespace vs::server {

// The communicators a data-parallel server talks on besides MpiRanks' own: one for the work
// rank 0 hands out, one for the cancels relayed during a render (app/mpi/cancel_relay.h), so
// that no message of one is ever taken for the other. Made by every rank alike (collective).
class ServerComms {
public:
    explicit ServerComms(MPI_Comm world);
    ~ServerComms();
    ServerComms(const ServerComms&) = delete;
    ServerComms& operator=(const ServerComms&) = delete;
    MPI_Comm work = MPI_COMM_NULL, cancel = MPI_COMM_NULL;
};

// The summary of the whole volume `volume` is a part of: range and dims of the whole grid, the
// histogram summed over every rank's owned voxels. Collective, once at start.
VolumeSummary summarise_ranks(MpiRanks& ranks, const Volume& volume);

// Rank 0's backend (app/server/README.md, Render backends): each render hands the scene's JSON
// to the other ranks, renders rank 0's part in step with theirs (app/mpi/lockstep_render.h) and
// returns the composite, one per progressive level. The destructor tells the other ranks to stop.
class MpiBackend : public RenderBackend {
public:
    // `base_dir` resolves the paths of the scenes a pick hands out (the opening scene's);
    // `labels`: the opened scene's label map on rank 0's part (null: none).
    MpiBackend(MpiRanks& ranks, const ServerComms& comms, VolumePtr volume, VolumeSummary summary,
               std::string base_dir, SceneLabelsPtr labels = nullptr);
    ~MpiBackend() override;
    const VolumeSummary& volume() const override { return summary_; }
    RenderResult render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) override;
    void add_render_stats(nlohmann::json& stats) const override;
    // Hands the scene out with the "complete" tag: every rank completes its own cache
    // (app/mpi/lockstep_completion.h), cancelled through the same relay as a render.
    IdleCompletion complete_cache(const Scene& scene, const CancelToken& cancel) override;
    // The questions of a client without the voxels: handed to every rank, each answering the
    // share its box owns, reduced to rank 0 (mpi_questions.h), so each answer is the
    // one-process server's. They need every rank, which a render holds: they wait for its end.
    SliceImage slice(const SliceRequest& request) override;
    ProbeSample probe(glm::dvec3 world) override;
    std::optional<glm::dvec3> pick(const Scene& scene, const PickRequest& request) override;
    FocusMaps focus_maps(const FocusRequest& request) override;
    VolumeDescription describe(UnitsSetting units) override;
    bool answers_between_levels() const override { return false; }

private:
    MpiRanks& ranks_;
    const ServerComms& comms_;
    VolumePtr volume_;
    VolumeSummary summary_;
    RenderCaches caches_;
    SceneLabelsPtr labels_;      // the scenes' label map on rank 0's part, kept while they name it
    nlohmann::json rank_stats_;  // of the last render
    std::string base_dir_;
    // The whole volume described (its header, the reduced fine histogram), made at the first
    // volume_facts question, and the explorer's facts over it.
    VolumePtr whole_;
    ui::VolumeFactsCache facts_;
    RankAnswer ask(const std::string& question);
};

// Every rank but 0: renders its part of each scene rank 0 hands out, on caches kept from one
// render to the next, and answers its share of each question (mpi_questions.h), until rank 0's
// MpiBackend stops. `base_dir` resolves the scenes' paths; `labels` is the opened scene's label
// map on this rank's part (null: none).
void serve_rank_renders(MpiRanks& ranks, const ServerComms& comms, const VolumePtr& volume, const std::string& base_dir,
                        SceneLabelsPtr labels = nullptr);

}  // namespace vs::server
