// The three run sizes: full (the numbers for the README), quick (< 2 min), smoke (< 20 s, for CTest).
#include "bench_plan.h"

namespace vs::bench {

Plan make_plan(const std::string& mode, const std::string& cthead) {
    Plan p;
    p.mode = mode;
    const SceneSpec ml128{"marschner-lobb-128", "marschner-lobb", {128, 128, 128}, ""};
    const SceneSpec ml256{"marschner-lobb-256", "marschner-lobb", {256, 256, 256}, ""};
    const SceneSpec head{"head-256x256x128", "head", {256, 256, 128}, ""};
    const SceneSpec ct{"ct-head", "", {0, 0, 0}, cthead};
    const SweepGrid full_grid{{2, 1, 0.5, 0.25}, {8, 16}, {GradientMethod::central, GradientMethod::sobel},
                              {0.0, 1.0 / 1024.0, 1.0 / 256.0}};
    if (mode == "smoke") {
        // Every path and both sweep paths once, on a volume too small to take any time.
        p.scenes = {{"marschner-lobb-32", "marschner-lobb", {32, 32, 32}, ""}};
        p.sizes = {64};
        p.repeats = {0, 2, 2, 0.0};
        p.sweep_scenes = {"marschner-lobb-32"};
        p.sweep_size = 32;
        p.grid = {{1.0}, {8, 16}, {GradientMethod::central}, {0.0, 1.0 / 256.0}};
        p.vtk = false;
    } else if (mode == "quick") {
        p.scenes = {ml128};
        p.sizes = {256};
        p.repeats = {1, 3, 5, 5.0};
        p.sweep_scenes = {"marschner-lobb-128"};
        p.sweep_size = 64;
        p.grid = {{1.0, 0.5}, {16}, {GradientMethod::central}, {0.0, 1.0 / 256.0}};
        p.vtk_repeats = 3;
    } else {
        p.scenes = {ml128, ml256, head, ct};
        p.sizes = {256, 512, 1024};
        p.repeats = {1, 3, 7, 10.0};
        p.sweep_scenes = {"marschner-lobb-256", "head-256x256x128"};
        p.sweep_size = 128;
        p.grid = full_grid;
        p.big = 1024;
    }
    return p;
}

}  // namespace vs::bench
