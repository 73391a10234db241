// Listing this machine's folders for the Open dialog.
#include "folder_source.h"

#include <filesystem>
#include <utility>

namespace vs::ui {
namespace fs = std::filesystem;

void LocalFolders::ask(const std::string& folder, bool all_files) {
    std::error_code ec;
    const fs::path abs = fs::absolute(folder.empty() ? fs::current_path(ec) : fs::path(folder), ec).lexically_normal();
    FolderListing l;
    try {
        l.entries = list_folder(abs.string(), all_files);
        l.folder = abs.string();
    } catch (const std::exception& e) {
        l.error = e.what();
        l.entries.clear();
    }
    answer_ = std::move(l);
}

std::optional<FolderListing> LocalFolders::take() { return std::exchange(answer_, std::nullopt); }

std::vector<std::string> LocalFolders::places(const std::vector<std::string>& recent) const {
    std::error_code ec;
    return browser_places(recent, fs::current_path(ec).string());
}

}  // namespace vs::ui
