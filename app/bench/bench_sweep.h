// Time against error: a sweep of sampling settings, each measured against the reference mode.
#pragma once

#include <string>
#include <vector>

#include "bench_scenes.h"
#include "bench_timing.h"

namespace vs::bench {

struct SweepGrid {
    std::vector<double> steps;   // voxel steps
    std::vector<int> bits;       // value_bits of the cache (the fresh path has no cache: not swept)
    std::vector<GradientMethod> gradients;
    std::vector<double> erts;    // early-termination thresholds on transmittance
    std::vector<bool> preintegrated{false, true};  // sampling.preintegrated
};

struct SweepRow {
    std::string scene;
    std::string renderer;  // "vseeds", "vseeds-preintegrated" or "vtk"
    RenderPath path = RenderPath::fresh;  // fresh (render.cache=false) or recomposite (after an opacity edit)
    int size = 0;
    double step = 0.0;
    int bits = 0;               // 0: not applicable
    std::string gradient;       // central, sobel; "vtk" for VTK's encoded normals
    double ert = -1.0;          // < 0: not applicable (VTK terminates at its own fixed threshold)
    Summary ms, cpu;  // wall and process CPU time
    double rmse = 0.0, max_abs = 0.0;
    std::string error_against;  // what the error is measured against
    bool pareto = false;
};

// Renders every grid point of `b` at size x size on both paths and compares each image with
// the reference-mode render of the same gradient method.
std::vector<SweepRow> run_sweep(const BenchScene& b, int size, const SweepGrid& grid, const Repeats& repeats);

// Marks, within each (scene, renderer, path), the rows no other row beats on both time and RMSE.
void mark_pareto(std::vector<SweepRow>& rows);

const char* gradient_name(GradientMethod g);

}  // namespace vs::bench
