// A temporary file in the target's folder (same file system, so the rename is atomic).
#include "atomic_file.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace vs {

void write_file_atomically(const std::string& path, const std::string& text) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
    std::error_code ec;
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            fs::remove(tmp, ec);
            throw std::runtime_error("cannot be written");
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        const std::string why = ec.message();
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot be replaced: " + why);
    }
}

}  // namespace vs
