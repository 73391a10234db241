// Starting and ending MPI for vseeds-render, only when mpirun launched the process.
#pragma once

namespace vs {

// Whether this process was started by mpirun (Open MPI's launcher, or a PMI/PMIx launcher such
// as srun, sets the job's size in the environment). A plain run never starts MPI.
bool launched_by_mpirun();

// MPI_Init for the process's life, MPI_Finalize at its end. `threads`: MPI is called from more
// than one thread at a time (vseeds-server's ranks listen for a cancel while they render), so
// MPI_THREAD_MULTIPLE is required; throws std::runtime_error when this MPI does not provide it.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv, bool threads = false);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
};

}  // namespace vs
