// Reading a small side file whole, refusing folders, FIFOs and devices before opening them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace vs {

// `text`, or why not in `problem`, worded to follow the file's name ("does not exist", "is a
// folder, not a file", "is not a regular file ..."). Only regular files are opened, so a FIFO
// cannot hang the reader and a folder cannot make the stream throw.
struct TextFile {
    std::optional<std::string> text;
    bool unreadable = false;  // the file could not be opened at all
    std::string problem;
};
TextFile read_text_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace vs
