// vseeds-render as one rank of `mpirun -np N vseeds-render`: a box of the volume each, the whole volume's statistics by reduction, direct-send compositing.
#pragma once

#include <cstddef>

#include <mpi.h>

#include "mpi_session.h"
#include "render_ranks.h"

namespace vs {

// The steps of app/render_ranks.h for a rank of MPI_COMM_WORLD (app/README.md, Data-parallel
// runs): part `rank` of split_grid(dims, ranks) is this rank's, loaded with the ghost the run's
// longest step needs; the value range and the map choice's histogram are reductions over every
// rank's owned voxels; images are composited by direct send and written by rank 0.
class MpiRanks : public RenderRanks {
public:
    MpiRanks();

    int count() const override { return size_; }
    int rank() const override { return rank_; }
    VolumePtr load(const Scene& scene, double max_step_voxels) override;
    VolumeValues values(const Volume& volume) override;
    void agree(std::exception_ptr failure, bool name_rank) override;
    Image finish(const Scene& scene, const VolumePtr& volume, RenderResult& result) override;
    void add_rank_stats(nlohmann::json& stats, const RenderStats& mine, double wall_ms) override;
    void abort_run() override;

private:
    MPI_Comm comm_ = MPI_COMM_WORLD;
    int rank_ = 0, size_ = 1;
    Image composite_;               // rank 0: the last frame's composited partial image
    std::size_t bytes_sent_ = 0;    // by the last finish
};

}  // namespace vs
