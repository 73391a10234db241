// What a vseeds-bench run measures: scenes, image sizes, repeats and the sweep grid, per mode.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "bench_sweep.h"
#include "bench_timing.h"

namespace vs::bench {

struct SceneSpec {
    std::string name;
    std::string phantom;  // a built-in phantom, or empty for `path`
    glm::ivec3 size{0};
    std::string path;     // a volume file (the CT head)
};

struct Plan {
    std::string mode;  // full, quick, smoke
    std::vector<SceneSpec> scenes;
    std::vector<int> sizes;
    Repeats repeats;
    std::vector<std::string> sweep_scenes;  // names from `scenes`
    int sweep_size = 128;
    SweepGrid grid;
    bool vtk = true;
    int vtk_repeats = 5;
    int big = 0;        // edge of the big-volume case (0: none), rendered at big_image^2
    int big_image = 512;
    std::vector<std::string> measures;  // only these path measures (and "fresh"); empty: all
};

// The plan for `mode`; `cthead` is the CT head's path (skipped by the run if it will not load).
Plan make_plan(const std::string& mode, const std::string& cthead);

}  // namespace vs::bench
