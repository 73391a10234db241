// vseeds-render as one rank of `mpirun -np N vseeds-render`: a box of the volume each, the whole volume's statistics by reduction, direct-send compositing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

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
    std::uint64_t sum(std::uint64_t mine) override;
    void agree(std::exception_ptr failure, bool name_rank) override;
    Image finish(const Scene& scene, const VolumePtr& volume, RenderResult& result) override;
    void add_rank_stats(nlohmann::json& stats, const RenderStats& mine, double wall_ms) override;
    void abort_run() override;

    // finish() for one progressive level (or, from finish, the whole render): every rank's
    // `partial` composited into rank 0's kept composite over the union of the ranks' `mine`
    // rectangles (the whole image when the size changed or after forget_composite), which
    // `united` receives. Collective. Rank 0 gets the composite over the background.
    // `count_behind_opaque`: the render's final composite, whose samples behind opaque pixels
    // (behind_opaque.h) the next add_rank_stats reports.
    Image composite(const Scene& scene, const VolumePtr& volume, const Image& partial, const Rect& mine,
                    Rect* united = nullptr, bool count_behind_opaque = false);
    // The composite no longer matches the ranks' images (a render abandoned after some of its
    // levels were composited): the next composite covers the whole image, and the abandoned
    // render's composite times are not counted as the next render's.
    void forget_composite() {
        composite_ = {};
        composite_ms_ = preview_composite_ms_ = 0.0;
    }
    // The histogram of the whole volume `volume` is a part of, in `bins` equal bins over its
    // whole range: each rank counts its owned voxels, the counts are summed. Collective.
    std::vector<std::uint64_t> whole_histogram(const Volume& volume, int bins);
    MPI_Comm comm() const { return comm_; }

private:
    MPI_Comm comm_ = MPI_COMM_WORLD;
    int rank_ = 0, size_ = 1;
    Image composite_;               // rank 0: the last frame's composited partial image
    std::size_t bytes_sent_ = 0;    // by the composites since the last add_rank_stats
    // Their time (direct send and gather), and that of the ones made inside the render (its
    // previews), which the rank's render_ms leaves out.
    double composite_ms_ = 0.0, preview_composite_ms_ = 0.0;
    std::vector<std::uint64_t> behind_opaque_;  // rank 0: per rank, of the last final composite
};

// What a render changed, as the union of its levels' dirty rectangles (all of it when it
// reports none, nothing when it changed nothing): what finish() composites.
Rect rect_changed_by(const RenderResult& result);

}  // namespace vs
