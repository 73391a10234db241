// Why a path cannot be looked at, in errno's words: "does not exist" is said only when it is true.
#pragma once

#include <optional>
#include <string>

namespace vs {

// Nothing when stat() succeeds on `path` (following links); else the reason, worded to follow
// the path's name: "does not exist" when nothing is there (ENOENT, or a file where a folder
// should be), else "cannot be reached: " and errno's text ("Too many levels of symbolic links"
// for a link loop, "Permission denied" for a folder on the way without x permission), so that
// neither reads as a missing file.
std::optional<std::string> unreachable_reason(const std::string& path);

// True when the reason is that nothing is there (the caller may word that its own way).
bool is_missing(const std::string& reason);

}  // namespace vs
