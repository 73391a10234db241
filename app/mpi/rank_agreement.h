// Every rank learns whether any rank failed a step, and rank K's message when K failed first.
#pragma once

#include <exception>

#include <mpi.h>

namespace vs {

// Collective over `comm`: returns when no rank failed; otherwise throws RankFailure
// (app/render_ranks.h) on every rank, naming the lowest failed rank and carrying its message.
// The rank is named when `name_rank` is set or when not every rank failed (a failure all ranks
// had alike, such as a scene error, reads as the one-process message).
void agree_across_ranks(MPI_Comm comm, std::exception_ptr failure, bool name_rank);

}  // namespace vs
