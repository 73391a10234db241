// The explorer over the network: an opacity edit and a seed move through vseeds-server on the loopback address, stage by stage, against the same edits rendered in this process.
#pragma once

#include <string>
#include <vector>

namespace vs::bench {

struct RemoteBenchOptions {
    std::string server_exe;        // vseeds-server
    std::string mpirun = "mpirun";
    bool mpi_built = false;        // vseeds-server was built with MPI (its ranks can run under mpirun)
    std::string folder;            // the scene, the servers' logs and the report go here
    std::vector<int> ranks{1, 2};  // 1: the one-process server; N > 1: under mpirun -np N
    int volume = 256;              // Marschner-Lobb edge
    int image = 512;
    int edits = 9;                 // counted opacity edits and as many seed moves (medians)
};

// Renders the scene, then `edits` opacity edits and `edits` seed moves (after a warm-up of each)
// through the explorer's workers: the local RenderWorker on a volume loaded here, then a
// RemoteWorker (srgb8, as the explorer connects) on each server. Writes remote.json (every
// sample and the medians) and remote.md (the table) into the folder; returns the Markdown.
// Display (the explorer's texture upload) is not measured here: the explorer's state file
// has it (render.display_ms).
std::string run_remote_bench(const RemoteBenchOptions& o);

}  // namespace vs::bench
