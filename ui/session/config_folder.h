// The explorer's folder in the user's config space, where recent files and pane sizes live.
#pragma once

#include <filesystem>

namespace vs::ui {

// $XDG_CONFIG_HOME/vseeds (or ~/.config/vseeds); empty when neither is set. A non-empty
// `override_folder` (vseeds --config-dir) wins.
std::filesystem::path config_folder(const std::filesystem::path& override_folder = {});

}  // namespace vs::ui
