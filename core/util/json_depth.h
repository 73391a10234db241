// A bound on JSON nesting, checked before nlohmann::json's recursive parser sees the text.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace vs {

// nlohmann::json parses recursively, so a value nested 100000 deep overflows the stack; no
// scene, map or sequence file needs more than a handful of levels.
inline constexpr int kMaxJsonDepth = 64;

// "is nested deeper than 64 levels" when brackets outside strings nest deeper than `max_depth`,
// else nothing. A cheap scan: malformed text is left for the parser to report.
std::optional<std::string> json_depth_problem(std::string_view text, int max_depth = kMaxJsonDepth);

// "has the key \"a.b\" twice ..." when an object in well-formed `text` repeats a key (nlohmann
// keeps the last silently, so an edited scene could lose a setting unnoticed), else nothing.
std::optional<std::string> duplicate_key_problem(std::string_view text);

// No scene, map, sequence or replay file comes near this; a bigger one is a mistake.
inline constexpr std::uintmax_t kMaxJsonBytes = std::uintmax_t(64) << 20;

// A JSON file read, bounded and parsed: `value`, or why not in `problem`, worded to follow the
// file's name ("does not exist", "is a folder, not a file", "is nested deeper than 64 levels",
// "is not valid JSON: ...", "has the key ... twice"). Every JSON input (scenes, sequences, maps,
// replays) reads through this, so each gets the same bounds; only regular files are opened,
// so a FIFO cannot hang the reader.
struct JsonFile {
    std::optional<nlohmann::json> value;
    bool unreadable = false;  // the file could not be opened at all
    std::string problem;
};
JsonFile read_json_file(const std::string& path);
// The same checks on text already in memory.
JsonFile parse_json_text(std::string_view text);

}  // namespace vs
