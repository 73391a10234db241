// Every rank's completion under one cancel relay, then one reduction of what they did.
#include "lockstep_completion.h"

#include "cancel_relay.h"

namespace vs {

RanksCompletion complete_in_step(MpiRanks& ranks, MPI_Comm cancel_comm, const Scene& scene, const VolumePtr& volume,
                                 RenderCaches& caches, const CancelToken& cancel, bool scene_unreadable,
                                 const RenderPolicy& policy) {
    CompletionStats mine;
    bool failed = scene_unreadable;
    {
        CancelToken relayed;  // the other ranks' token, cancelled by the relay
        CancelRelay relay(cancel_comm, cancel, relayed);
        if (!failed) {
            try {
                mine = complete_sample_cache(scene, volume, caches, ranks.rank() == 0 ? cancel : relayed, policy);
            } catch (const std::exception&) {
                // Out of memory: this rank's cache stays as its render left it, which is still
                // valid; the totals say the completion did not finish.
                failed = true;
            }
        }
    }
    // completed as a minimum (all ranks), samples and bytes as sums, ms as a maximum.
    int completed = mine.completed && !failed ? 1 : 0;
    unsigned long long sums[2] = {mine.samples, caches.sample_cache_bytes()};
    double ms = mine.ms;
    MPI_Allreduce(MPI_IN_PLACE, &completed, 1, MPI_INT, MPI_MIN, ranks.comm());
    MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, ranks.comm());
    MPI_Allreduce(MPI_IN_PLACE, &ms, 1, MPI_DOUBLE, MPI_MAX, ranks.comm());
    return {completed == 1, ms, sums[0], sums[1]};
}

}  // namespace vs
