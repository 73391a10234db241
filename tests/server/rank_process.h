// A rank's process under mpirun, so a test or tool can signal rank 0 itself (a clean stop of
// every rank) instead of mpirun (which ends the job with SIGCONT, SIGTERM and SIGKILL a second apart).
#pragma once

namespace vs::server_test {

// The process id of rank `rank` among the children of mpirun `launcher_pid`, or -1.
int rank_pid(int launcher_pid, int rank);

}  // namespace vs::server_test
