// Writing a file atomically: a temporary beside the target, checked at every step, then a rename.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace vs {

// Writes `bytes` to `path` so that the target is either the old file or the complete new one,
// never half of it, even on a full disk or a crash. Every step is checked (open, each write,
// fsync, close, rename); a failure removes the temporary and throws std::runtime_error with a
// message naming the cause ("cannot be written: No space left on device", "is a folder", ...),
// which callers prefix with the file's name. A symbolic link is followed (its target is
// replaced, the link stays), an existing file keeps its permission bits, and temporaries left
// by a process that was killed while writing the same file are removed.
void write_file_atomically(const std::string& path, std::string_view bytes);

// The temporary write_file_atomically uses for `path` in process `pid` (for tests): a hidden
// name in the same folder, shortened so that it fits the file system's name limit.
std::string atomic_temporary_name(const std::string& path, long pid);

}  // namespace vs
