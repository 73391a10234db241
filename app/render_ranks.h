// What vseeds-render does differently as one rank of a data-parallel run (app/mpi) than as one process: these steps, and only these.
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/maps/map_choice.h"
#include "core/render/render_types.h"
#include "core/scene/scene.h"
#include "core/scene_file/scene_volume.h"

namespace vs {

// A failure some process of a run had, thrown on every process of the run once they agree on it
// (RenderRanks::agree): rank 0 reports it, and every process exits non-zero.
class RankFailure : public std::runtime_error {
public:
    RankFailure(int rank, bool name_rank, const std::string& message)
        : std::runtime_error(message), rank_(rank), name_rank_(name_rank) {}
    int rank() const { return rank_; }
    // False for failures every process had alike (a scene error): the message needs no rank.
    bool name_rank() const { return name_rank_; }

private:
    int rank_;
    bool name_rank_;
};

// The steps of vseeds-render that depend on how many processes render. This base class is the
// one process of a plain run, exactly as the program works without MPI; app/mpi/mpi_ranks.h
// overrides it for a rank of `mpirun -np N vseeds-render` (app/README.md, Data-parallel runs).
class RenderRanks {
public:
    virtual ~RenderRanks() = default;

    virtual int count() const { return 1; }
    virtual int rank() const { return 0; }
    // Rank 0 alone prints notes and writes the run's outputs.
    bool writes_outputs() const { return rank() == 0; }

    // The volume `scene` names, as this process renders it; `max_step_voxels` is the longest
    // sampling step of any render of the run, in voxels (a rank holds that much past its box).
    virtual VolumePtr load(const Scene& scene, double /*max_step_voxels*/) { return load_scene_volume(scene); }
    // What map choice reads of the whole volume `volume` is (a part of).
    virtual VolumeValues values(const Volume& volume) { return volume_values(volume); }
    // `mine` summed over every process (collective).
    virtual std::uint64_t sum(std::uint64_t mine) { return mine; }
    // Called by every process after a step that may fail on some of them, with what failed here
    // (or nothing): if any failed, every process throws. One process rethrows its own failure;
    // ranks throw RankFailure naming the lowest failed rank (`name_rank` false: unless all failed).
    virtual void agree(std::exception_ptr failure, bool /*name_rank*/) {
        if (failure) std::rethrow_exception(failure);
    }
    // Runs `work` on every process, then agree()s on how it went: a failure on any process
    // throws on all of them, so none is left waiting for the others in a later step.
    void together(bool name_rank, const std::function<void()>& work) {
        std::exception_ptr failure;
        try {
            work();
        } catch (...) {
            failure = std::current_exception();
        }
        agree(failure, name_rank);
    }
    // The displayable image of a render of `scene`: one process's image as it is; for ranks,
    // rank 0 gets the composite of every rank's partial image and the others an empty image.
    virtual Image finish(const Scene& /*scene*/, const VolumePtr& /*volume*/, RenderResult& result) {
        return std::move(result.image);
    }
    // Adds what the ranks did to one render's stats (`wall_ms`: its render and compositing).
    virtual void add_rank_stats(nlohmann::json& /*stats*/, const RenderStats& /*mine*/, double /*wall_ms*/) {}
    // A failure outside every agreed step: ends every rank (a rank left waiting would hang).
    virtual void abort_run() {}
};

}  // namespace vs
