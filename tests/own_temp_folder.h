// A temp folder of a test's own: the same machine runs the suites of other builds at once.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace vs::testing {

// A fresh folder `name` under the test temp folder, its own per process: test binaries of other
// builds (other worktrees on the same machine) run at the same time and would rewrite its files.
inline std::filesystem::path own_temp_folder(const std::string& name) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace vs::testing
