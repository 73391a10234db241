// Writing a text file atomically: a temporary beside the target, then a rename over it.
#pragma once

#include <stdexcept>
#include <string>

namespace vs {

// Throws std::runtime_error saying what failed ("cannot be written" / "cannot be replaced: ...");
// the target is either the old file or the complete new one, never half of it.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace vs
