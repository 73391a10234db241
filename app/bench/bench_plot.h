// Time-against-error plots of the sweep, drawn by gnuplot as PNG.
#pragma once

#include <string>
#include <vector>

#include "bench_results.h"

namespace vs::bench {

// One PNG per swept scene in `dir` (data and scripts beside them); returns the PNG file names,
// or none (with `why_not`) when gnuplot is missing or fails.
std::vector<std::string> plot_sweep(const BenchResults& r, const std::string& dir, std::string& why_not);

}  // namespace vs::bench
