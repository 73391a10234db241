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

// The kinds of input (the prefix of a crash file's name, the folder of a seed corpus) that the
// scene and label suites replay; the volume suite replays every other kind.
inline constexpr std::initializer_list<const char*> kSceneKinds = {"scene", "sequence", "set"};
inline constexpr std::initializer_list<const char*> kLabelKinds = {"table", "seg"};

inline bool is_one_of(const std::string& kind, std::initializer_list<const char*> kinds) {
    return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

// Calls visit(kind, path) for every recorded crash (tests/fuzz/crashes/KIND-NAME) whose kind
// `wanted(kind)` accepts; returns how many it visited.
template <class Wanted, class Visit>
int for_each_recorded_crash_where(const Wanted& wanted, const Visit& visit) {
    int crashes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(fuzz_folder() / "crashes")) {
        const std::string name = entry.path().filename().string();
        const auto dash = name.find('-');
        if (!entry.is_regular_file() || dash == std::string::npos) continue;
        const std::string kind = name.substr(0, dash);
        if (!wanted(kind)) continue;
        visit(kind, entry.path());
        ++crashes;
    }
    return crashes;
}

// The same for the crashes of `kinds`.
template <class Visit>
int for_each_recorded_crash(std::initializer_list<const char*> kinds, const Visit& visit) {
    return for_each_recorded_crash_where([&](const std::string& kind) { return is_one_of(kind, kinds); }, visit);
}

}  // namespace vs::fuzz
