// The explorer's folder in the user's config space, where recent files and pane sizes live.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/util/text_file.h"

namespace vs::ui {

// $XDG_CONFIG_HOME/vseeds (or ~/.config/vseeds); empty when neither is set. A non-empty
// `override_folder` (vseeds --config-dir) wins.
std::filesystem::path config_folder(const std::filesystem::path& override_folder = {});

// One of the explorer's side files (recent.txt, layout.json, NAME.explorer.json) read whole,
// regular files only (core/util/text_file.h). A missing file is simply absent; any other
// reason it cannot be used is said on stderr, naming the file, and it is ignored.
std::optional<std::string> read_side_file(const std::filesystem::path& path);
// Says on stderr that `path` was ignored and why (`problem` follows the file's name).
void report_ignored_side_file(const std::filesystem::path& path, const std::string& problem);

}  // namespace vs::ui
