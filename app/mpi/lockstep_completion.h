// The idle-time completion of the sample cache on every rank of a data-parallel server at once: each rank completes its own part's cache, a cancel on rank 0 reaching all of them.
#pragma once

#include <cstdint>

#include "core/render/cache_completion.h"
#include "core/render/render_types.h"
#include "mpi_ranks.h"

namespace vs {

// What the ranks' completions did together: completed only when every rank's did, the samples
// and the caches' bytes summed, `ms` the slowest rank's.
struct RanksCompletion {
    bool completed = false;
    double ms = 0.0;
    std::uint64_t samples = 0;
    std::uint64_t cache_bytes = 0;
};

// Collective over ranks.comm() and `cancel_comm` (a communicator for CancelRelay alone): every
// rank completes the cache its last render of `scene` left on `caches` (complete_sample_cache,
// each on its own part, so no rank waits for another until the end), then all meet once for the
// totals. `cancel` is rank 0's: when it fires, the relay cancels every rank's completion at its
// next row of rays. `scene_unreadable` (a rank that could not read the scene rank 0 sent):
// that rank completes nothing but still takes part, so the ranks stay in step. `policy` is the
// one this rank's render drew with (its label layer: the cache's key holds it).
RanksCompletion complete_in_step(MpiRanks& ranks, MPI_Comm cancel_comm, const Scene& scene, const VolumePtr& volume,
                                 RenderCaches& caches, const CancelToken& cancel, bool scene_unreadable = false,
                                 const RenderPolicy& policy = {});

}  // namespace vs
