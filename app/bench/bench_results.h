// Everything one vseeds-bench run measured, as the report and the plots read it.
#pragma once

#include <string>
#include <vector>

#include "bench_big.h"
#include "bench_memory.h"
#include "bench_paths.h"
#include "bench_sweep.h"

namespace vs::bench {

// VTK's times for one scene and image size (ms), from the same run as ours.
struct VtkTimes {
    struct Op {
        Summary wall, cpu;
    };
    std::string scene;
    int size = 0;
    Op first, opacity, colour, camera;
};

struct BenchResults {
    std::vector<PathRow> paths;
    std::vector<MemoryRow> memory;
    std::vector<BigVolumeRow> big;
    std::vector<VtkTimes> vtk;
    std::vector<SweepRow> sweep;
    std::vector<std::string> notes;  // skipped parts, machine load, settings: said in the summary
    std::string vtk_version;
    std::string mode;  // full, quick or smoke
    double total_seconds = 0.0;
};

}  // namespace vs::bench
