// A bound on JSON nesting, checked before nlohmann::json's recursive parser sees the text.
#pragma once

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

// A JSON file read, bounded and parsed: `value`, or why not in `problem`, worded to follow the
// file's name ("cannot be opened", "is nested deeper than 64 levels", "is not valid JSON: ...").
// Every JSON input (scenes, sequences, maps) reads through this, so each gets the depth bound.
struct JsonFile {
    std::optional<nlohmann::json> value;
    bool unreadable = false;  // the file could not be opened at all
    std::string problem;
};
JsonFile read_json_file(const std::string& path);

}  // namespace vs
