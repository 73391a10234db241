// Running vseeds-render as a user does, for the CLI tests: exit code, stderr, scratch files.
#pragma once

#include <string>

namespace vs::cli_test {

struct CliRun {
    int code;
    std::string err;
};

// The binary under test.
std::string binary();

// Runs `vseeds-render ARGS` through the shell (ARGS is shell text), stdout discarded.
CliRun run(const std::string& args);

// Runs the shell text `prefix` followed by `vseeds-render ARGS` (for ulimit, trap and the like).
CliRun run_after(const std::string& prefix, const std::string& args);

// A path in this process's scratch folder, with nothing there yet.
std::string temp(const std::string& name);

}  // namespace vs::cli_test
