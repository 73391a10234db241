// MPI start-up (with threads where asked) and shutdown.
#include "mpi_session.h"

#include <cstdlib>
#include <stdexcept>

#include <mpi.h>

namespace vs {

bool launched_by_mpirun() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
        if (std::getenv(name)) return true;
    return false;
}

MpiSession::MpiSession(int& argc, char**& argv, bool threads) {
    if (!threads) {
        MPI_Init(&argc, &argv);
        return;
    }
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_MULTIPLE, &provided);
    if (provided < MPI_THREAD_MULTIPLE) {
        MPI_Finalize();
        throw std::runtime_error("this MPI library does not allow calls from several threads at once "
                                 "(MPI_THREAD_MULTIPLE), which the server's ranks need to hear a cancel mid-render");
    }
}

MpiSession::~MpiSession() { MPI_Finalize(); }

}  // namespace vs
