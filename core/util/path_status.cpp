// stat() and errno, so that ELOOP and EACCES are not folded into "not found" as std::filesystem's exists() does.
#include "path_status.h"

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

namespace vs {

namespace {
constexpr const char* kMissing = "does not exist";
}

std::optional<std::string> unreachable_reason(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) return std::nullopt;
    if (errno == ENOENT || errno == ENOTDIR) return std::string(kMissing);
    return std::string("cannot be reached: ") + std::strerror(errno);
}

bool is_missing(const std::string& reason) { return reason == kMissing; }

}  // namespace vs
