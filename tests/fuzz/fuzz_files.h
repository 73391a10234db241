// For the suites that replay the fuzzers' inputs: where the seed corpora and recorded crashes are, and a file's bytes.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>

namespace vs::fuzz {

// tests/fuzz in the source tree (VSEEDS_SOURCE_DIR, which the replaying suites define).
inline std::filesystem::path fuzz_folder() { return std::filesystem::path(VSEEDS_SOURCE_DIR) / "tests/fuzz"; }

inline std::string file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Calls visit(kind, path) for every seed of the corpora of `kinds` (tests/fuzz/corpus/KIND/);
// returns how many there were.
template <class Visit>
int for_each_seed(std::initializer_list<const char*> kinds, const Visit& visit) {
    int seeds = 0;
    for (const std::string kind : kinds)
        for (const auto& entry : std::filesystem::directory_iterator(fuzz_folder() / "corpus" / kind)) {
            visit(kind, entry.path());
            ++seeds;
        }
    return seeds;
}

// Calls visit(kind, path) for every recorded crash of `kinds` (tests/fuzz/crashes/KIND-HASH).
template <class Visit>
void for_each_recorded_crash(std::initializer_list<const char*> kinds, const Visit& visit) {
    for (const auto& entry : std::filesystem::directory_iterator(fuzz_folder() / "crashes")) {
        const std::string name = entry.path().filename().string();
        const std::string kind = name.substr(0, name.find('-'));
        if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) visit(kind, entry.path());
    }
}

}  // namespace vs::fuzz
