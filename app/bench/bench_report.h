// The run's CSV files and its markdown summary (also printed): our times, VTK's, ratios, budgets.
#pragma once

#include <string>
#include <vector>

#include "bench_results.h"

namespace vs::bench {

void write_paths_csv(const BenchResults& r, const std::string& path);
void write_sweep_csv(const BenchResults& r, const std::string& path);
// The rows write_sweep_csv wrote (for re-plotting a run without running it again).
std::vector<SweepRow> read_sweep_csv(const std::string& path);
// `plots` are PNG file names (relative to the summary's folder) to link under the sweep table.
std::string summary_markdown(const BenchResults& r, const std::vector<std::string>& plots);

}  // namespace vs::bench
