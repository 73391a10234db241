// A bound on JSON nesting, checked before nlohmann::json's recursive parser sees the text.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vs {

// nlohmann::json parses recursively, so a value nested 100000 deep overflows the stack; no
// scene, map or sequence file needs more than a handful of levels.
inline constexpr int kMaxJsonDepth = 64;

// "is nested deeper than 64 levels" when brackets outside strings nest deeper than `max_depth`,
// else nothing. A cheap scan: malformed text is left for the parser to report.
std::optional<std::string> json_depth_problem(std::string_view text, int max_depth = kMaxJsonDepth);

// The whole of a file's text; nothing when it cannot be opened.
std::optional<std::string> read_text_file(const std::string& path);

}  // namespace vs
