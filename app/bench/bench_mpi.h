// Data-parallel runs: vseeds-render under mpirun at 1 to N ranks on one scene and its edits, per path and per rank.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vs::bench {

struct MpiBenchOptions {
    std::string render_exe;       // vseeds-render
    std::string mpirun = "mpirun";
    std::string folder;           // scene, sequence, stats and the report go here
    std::vector<int> ranks{1, 2, 3, 4};
    int repeats = 3;              // runs per rank count; medians are reported
    int volume = 256;             // Marschner-Lobb edge
    int image = 512;
    std::string volume_file;      // instead of the phantom: this file (e.g. a big raw scan)
};

// The data-parallel and remote runs' scene: Marschner-Lobb at `volume`^3 (or `volume_file`) at
// `image`^2, step 0.5 voxel, the matte on with one seed at the centre, radius a tenth of the edge.
nlohmann::json seed_scene_json(int volume, int image, const std::string& volume_file = "");

// Runs the scene and its edits (fill, opacity and colour re-composites, a seed moved, a camera
// move) at every rank count, `repeats` times, and writes mpi.csv and mpi.md into the folder:
// per step the wall time, the slowest and fastest rank's render, the compositing (wall minus
// slowest render), the bytes all ranks sent, each rank's samples and peak RSS. Also the same
// scene through vseeds-render without mpirun, the one-process baseline. Returns the Markdown.
std::string run_mpi_bench(const MpiBenchOptions& o);

}  // namespace vs::bench
