// For the suites that replay the fuzzers' inputs: where the seed corpora and recorded crashes are, and a file's bytes.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace vs::fuzz {

// tests/fuzz in the source tree (VSEEDS_SOURCE_DIR, which the replaying suites define).
inline std::filesystem::path fuzz_folder() { return std::filesystem::path(VSEEDS_SOURCE_DIR) / "tests/fuzz"; }

inline std::string file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace vs::fuzz
