// The render server under mpirun: rank 0 serves the client with an MpiBackend, every other rank renders its part of whatever rank 0 hands out (built only where MPI is found).
#pragma once

#include <mpi.h>

#include "app/mpi/mpi_ranks.h"
#include "core/render/renderer.h"
#include "open_scene.h"
#include "render_backend.h"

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
    MpiBackend(MpiRanks& ranks, const ServerComms& comms, VolumePtr volume, VolumeSummary summary);
    ~MpiBackend() override;
    const VolumeSummary& volume() const override { return summary_; }
    RenderResult render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) override;
    void add_render_stats(nlohmann::json& stats) const override;
    // Hands the scene out with the "complete" tag: every rank completes its own cache
    // (app/mpi/lockstep_completion.h), cancelled through the same relay as a render.
    IdleCompletion complete_cache(const Scene& scene, const CancelToken& cancel) override;
    // The voxel questions of a client without the voxels need the whole volume, which no rank
    // holds: each is refused with a message saying so (the explorer over a data-parallel
    // server renders, but its slicer, probe and picks wait for a backend that gathers them).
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
    nlohmann::json rank_stats_;  // of the last render
};

// Every rank but 0: renders its part of each scene rank 0 hands out, on caches kept from one
// render to the next, until rank 0's MpiBackend stops. `base_dir` resolves the scene's paths.
void serve_rank_renders(MpiRanks& ranks, const ServerComms& comms, const VolumePtr& volume, const std::string& base_dir);

}  // namespace vs::server
