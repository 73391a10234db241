// Running a program as a child of the bench: to its end (exit code, wall time, peak RSS) or left running (a server).
#pragma once

#include <string>
#include <vector>

namespace vs::bench {

// Runs args (args[0] found on PATH when it has no slash) to completion, its stderr into
// `stderr_file`; the wall time and the peak RSS of the child (and its own children: mpirun's
// ranks) from wait4. Returns the exit code (128 + signal when killed).
int run_child(const std::vector<std::string>& args, const std::string& stderr_file, double& wall_s, double& peak_rss_gb);

// Starts args as run_child does, without waiting: its stdout into `stdout_file` (when not
// empty) and its stderr into `stderr_file`. Returns its pid; throws when it cannot start.
int spawn_child(const std::vector<std::string>& args, const std::string& stdout_file, const std::string& stderr_file);

// SIGTERM to `pid`, then SIGKILL if it has not ended within `grace_ms`; reaps it.
void stop_child(int pid, int grace_ms = 10000);

// The file's last non-empty line (a failed child's message).
std::string last_line(const std::string& file);

}  // namespace vs::bench
