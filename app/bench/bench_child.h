// Running a program as a child of the bench: its exit code, wall time and peak RSS.
#pragma once

#include <string>
#include <vector>

namespace vs::bench {

// Runs args (args[0] found on PATH when it has no slash) to completion, its stderr into
// `stderr_file`; the wall time and the peak RSS of the child (and its own children: mpirun's
// ranks) from wait4. Returns the exit code (128 + signal when killed).
int run_child(const std::vector<std::string>& args, const std::string& stderr_file, double& wall_s, double& peak_rss_gb);

// The file's last non-empty line (a failed child's message).
std::string last_line(const std::string& file);

}  // namespace vs::bench
