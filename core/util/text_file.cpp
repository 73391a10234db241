// Small side files read whole, regular files only.
#include "text_file.h"

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "path_status.h"

namespace vs {

TextFile read_text_file(const std::string& path, std::uintmax_t max_bytes) {
    // A folder, FIFO or device would make the stream fail obscurely or block forever.
    if (const auto reason = unreachable_reason(path)) return {std::nullopt, true, *reason};
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(status)) return {std::nullopt, true, "is a folder, not a file"};
    if (!std::filesystem::is_regular_file(status))
        return {std::nullopt, true, "is not a regular file (a FIFO, socket or device cannot be read)"};
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (size > max_bytes)
        return {std::nullopt, false, "is larger than " + std::to_string(max_bytes >> 20) + " MB, too large for this file"};
    std::ifstream in(path, std::ios::binary);
    if (!in) return {std::nullopt, true, std::string("cannot be opened: ") + std::strerror(errno)};
    // Opened but taken at its word and not read: the kernel's pseudo-files say they hold 0
    // bytes, and a read of one (/proc/kmsg) waits for the kernel.
    if (size == 0 && !ec) return {std::string(), false, ""};
    return {std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), false, ""};
}

}  // namespace vs
