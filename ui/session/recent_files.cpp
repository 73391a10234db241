// Recent files as one path per line; failures to read or write are not worth bothering the user.
#include "recent_files.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config_folder.h"

namespace vs::ui {
namespace {

std::filesystem::path recent_path(const std::filesystem::path& folder) {
    return folder.empty() ? folder : folder / "recent.txt";
}

}  // namespace

std::vector<std::string> load_recent_files(const std::filesystem::path& folder) {
    std::vector<std::string> files;
    const auto path = recent_path(folder);
    if (path.empty()) return files;
    const auto text = read_side_file(path);
    if (!text) return files;
    std::istringstream in(*text);
    for (std::string line; std::getline(in, line) && files.size() < kMaxRecentFiles;)
        if (!line.empty()) files.push_back(line);
    return files;
}

void save_recent_files(const std::filesystem::path& folder, const std::vector<std::string>& files) {
    const auto path = recent_path(folder);
    if (path.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream out(path);
    for (const std::string& f : files) out << f << '\n';
}

void add_recent_file(std::vector<std::string>& files, const std::string& path) {
    files.erase(std::remove(files.begin(), files.end(), path), files.end());
    files.insert(files.begin(), path);
    if (files.size() > kMaxRecentFiles) files.resize(kMaxRecentFiles);
}

}  // namespace vs::ui
