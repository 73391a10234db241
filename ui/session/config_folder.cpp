// Finding the config folder from the environment.
#include "config_folder.h"

#include <cstdlib>
#include <iostream>

#include "core/util/escaped_text.h"

namespace vs::ui {

std::filesystem::path config_folder(const std::filesystem::path& override_folder) {
    if (!override_folder.empty()) return override_folder;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "vseeds";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".config" / "vseeds";
    return {};
}

std::optional<std::string> read_side_file(const std::filesystem::path& path) {
    // Side files are a few kilobytes; a big one is not ours.
    TextFile file = read_text_file(path.string(), std::uintmax_t(1) << 20);
    if (!file.text && file.problem != "does not exist") report_ignored_side_file(path, file.problem);
    return std::move(file.text);
}

void report_ignored_side_file(const std::filesystem::path& path, const std::string& problem) {
    std::cerr << "vseeds: " << one_line(path.string() + " " + problem) << "; ignored\n";
}

}  // namespace vs::ui
