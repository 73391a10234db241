// The list of recently opened files, kept in the user's config folder between sessions.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vs::ui {

inline constexpr std::size_t kMaxRecentFiles = 10;

// FOLDER/recent.txt (FOLDER: ui/session/config_folder.h); missing or unreadable gives none.
std::vector<std::string> load_recent_files(const std::filesystem::path& folder);
void save_recent_files(const std::filesystem::path& folder, const std::vector<std::string>& files);
// Moves `path` to the front, dropping duplicates and the oldest beyond kMaxRecentFiles.
void add_recent_file(std::vector<std::string>& files, const std::string& path);

}  // namespace vs::ui
