// Every rank's run of values, each of its own length, gathered to rank 0 in rank order (MPI_Gather of the lengths, then MPI_Gatherv).
#pragma once

#include <cstddef>
#include <vector>

#include <mpi.h>

namespace vs {

// What rank 0 receives: every rank's values one after another, and where each rank's begin and
// how many they are (empty on the other ranks).
template <class T>
struct Gathered {
    std::vector<T> all;
    std::vector<int> counts, offsets;
};

// Collective over `comm`: `count` values of MPI type `type` at `mine` from every rank.
template <class T>
Gathered<T> gather_varying(MPI_Comm comm, const T* mine, int count, MPI_Datatype type) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    Gathered<T> g;
    if (rank == 0) {
        g.counts.resize(static_cast<std::size_t>(size));
        g.offsets.resize(g.counts.size());
    }
    MPI_Gather(&count, 1, MPI_INT, g.counts.data(), 1, MPI_INT, 0, comm);
    if (rank == 0) {
        int total = 0;
        for (std::size_t r = 0; r < g.counts.size(); ++r) {
            g.offsets[r] = total;
            total += g.counts[r];
        }
        g.all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(mine, count, type, g.all.data(), g.counts.data(), g.offsets.data(), type, 0, comm);
    return g;
}

}  // namespace vs
