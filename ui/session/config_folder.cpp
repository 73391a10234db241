// Finding the config folder from the environment.
#include "config_folder.h"

#include <cstdlib>

namespace vs::ui {

std::filesystem::path config_folder(const std::filesystem::path& override_folder) {
    if (!override_folder.empty()) return override_folder;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "vseeds";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".config" / "vseeds";
    return {};
}

}  // namespace vs::ui
