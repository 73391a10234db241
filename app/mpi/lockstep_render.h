// One render on every rank of a data-parallel server, in step at each progressive level: a composite per level for rank 0, a cancel on any rank stopping all of them at the same level.
#pragma once

#include <exception>
#include <functional>

#include <nlohmann/json.hpp>

#include "core/render/renderer.h"
#include "mpi_ranks.h"

namespace vs {

// What rank 0 is shown of each level: the composite over the background so far and the union
// of the ranks' dirty rectangles (stride 1 for the finished image).
using CompositeCallback = std::function<void(const Image&, const LevelReport&)>;

// What a render in step returns: on rank 0 the composite, with rank 0's stats but the path the
// costliest any rank took (parts may differ: a seed edit may leave one rank's image unchanged)
// and the levels composited; on the others their own result, the image empty. `rank_stats` is
// what MpiRanks::add_rank_stats gave rank 0 (ranks, per_rank, samples summed).
struct InStepResult {
    RenderResult result;
    nlohmann::json rank_stats = nlohmann::json::object();
};

// Collective over ranks.comm() and `cancel_comm` (a communicator for CancelRelay alone): every
// rank renders its part of the same `scene` on its own `caches`, then the ranks composite once
// per level by direct send (MpiRanks::composite). Ranks report their levels in step: a rank that
// ends early (its part shows nothing new) keeps taking part with its final image until every
// rank has ended. `cancel` is rank 0's: it reaches the other ranks' renders between tiles
// (CancelRelay), and at the next level every rank throws RenderCancelled. A render that fails
// on some rank throws RankFailure on all (a scene every rank refuses names no rank). An
// exception out of `on_composite` (rank 0's client gone) stops every rank the same way and is
// rethrown on rank 0. `failed_here`: what this rank could not do before the render (read the
// scene rank 0 sent): it renders nothing and stops every rank as a failed render would.
// `policy` is this rank's: its label layer is the scene's map on this rank's part.
InStepResult render_in_step(MpiRanks& ranks, MPI_Comm cancel_comm, const Scene& scene, const VolumePtr& volume,
                            RenderCaches& caches, const CancelToken& cancel, const CompositeCallback& on_composite,
                            std::exception_ptr failed_here = nullptr, const RenderPolicy& policy = {});

}  // namespace vs
