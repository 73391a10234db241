// Where a fuzz harness writes its input to be read back as a file: a folder of this process's own.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace vs::fuzz {

// "<temp>/vseeds-fuzz-<pid>/input", the folder made on first use; harnesses add an extension.
inline const std::string& scratch_input_stem() {
    static const std::string stem = [] {
        const auto dir = std::filesystem::temp_directory_path() / ("vseeds-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return (dir / "input").string();
    }();
    return stem;
}

}  // namespace vs::fuzz
