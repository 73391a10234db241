// Listing folders for the Open dialog with the loaders' own rules.
#include "file_browser_model.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/io/folder_listing.h"
#include "core/io/format_readers.h"

namespace vs::ui {
namespace fs = std::filesystem;

EntryKind kind_of_file(const std::string& name) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    auto ends = [&](const char* s) {
        const std::string suffix(s);
        return n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (ends(".vseeds.json")) return EntryKind::scene;  // not every JSON file (maps, state dumps) is a scene
    for (const char* s : {".nrrd", ".nhdr", ".nii", ".nii.gz", ".hdr", ".img", ".img.gz", ".mha", ".mhd", ".dcm",
                          ".tif", ".tiff", ".raw", ".raw.gz"})
        if (ends(s)) return EntryKind::volume;
    return EntryKind::other;
}

std::vector<BrowserEntry> list_folder(const std::string& folder, bool all_files) {
    std::error_code ec;
    fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw std::runtime_error("cannot read the folder " + folder + ": " + ec.message());
    std::vector<BrowserEntry> folders, files;
    for (const fs::directory_entry& e : it) {
        const std::string name = e.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (e.is_directory(ec)) {
            const bool dicom = io::folder_has_dicom(e.path().string());
            folders.push_back({name, dicom ? EntryKind::dicom_folder : EntryKind::folder});
        } else {
            const EntryKind kind = kind_of_file(name);
            if (all_files || kind != EntryKind::other) {
                const std::uintmax_t bytes = e.file_size(ec);
                files.push_back({name, kind, ec ? 0 : std::uint64_t(bytes)});
            }
        }
    }
    auto by_name = [](const BrowserEntry& a, const BrowserEntry& b) { return io::natural_less(a.name, b.name); };
    std::sort(folders.begin(), folders.end(), by_name);
    std::sort(files.begin(), files.end(), by_name);
    folders.insert(folders.end(), files.begin(), files.end());
    return folders;
}

std::vector<std::string> browser_places(const std::vector<std::string>& recent, const std::string& working_folder) {
    std::vector<std::string> places;
    auto add = [&](const fs::path& p) {
        std::error_code ec;
        if (p.empty() || !fs::is_directory(p, ec)) return;
        const std::string s = p.lexically_normal().string();
        if (std::find(places.begin(), places.end(), s) == places.end()) places.push_back(s);
    };
    if (const char* home = std::getenv("HOME")) add(home);
    add(working_folder);
    for (const std::string& r : recent) add(fs::path(r).parent_path());
    return places;
}

}  // namespace vs::ui
