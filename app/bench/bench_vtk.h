// The VTK side of the comparison: runs vtk_reference.py on the bench's volume and view.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_scenes.h"

namespace vs::bench {

struct VtkOptions {
    std::string python = "/usr/bin/python3";
    std::string script;    // app/bench/vtk_reference.py
    std::string work_dir;  // where the raw volumes, requests and answers go
    int threads = 2;
};

class VtkRunner {
public:
    explicit VtkRunner(VtkOptions options);
    // False (with the reason) when python3-vtk9 or xvfb-run is missing or VTK will not render.
    bool available(std::string& why_not);

    // VTK timings in ms per image size: lists under first, opacity, colour and camera.
    nlohmann::json timings(const BenchScene& b, const std::vector<int>& sizes, int repeats);
    // VTK at each step against VTK at a step `refine` times finer, at size x size.
    nlohmann::json convergence(const BenchScene& b, int size, const std::vector<double>& steps,
                               double refine, int repeats);

private:
    nlohmann::json run(const BenchScene& b, nlohmann::json request);
    std::string raw_file(const BenchScene& b);
    VtkOptions o_;
};

}  // namespace vs::bench
