// Helpers shared by the map tests: temporary files and JSON written to them.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace vs::testing {

// A fresh folder under the test temp dir, named for the running test.
inline std::string fresh_dir(const std::string& name) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / ("vseeds_maps_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

inline std::string write_text(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

}  // namespace vs::testing
