// What the MPI unit tests ask of MPI_COMM_WORLD.
#pragma once

#include <mpi.h>

namespace vs::mpi_test {

inline int world_rank() {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

inline int world_size() {
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
}

}  // namespace vs::mpi_test
