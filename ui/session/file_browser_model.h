// The Open dialog's model: a folder's entries the loaders can read (volumes by suffix, scene
// files, DICOM folders as one volume), and the places to start from. No ImGui or GL here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vs::ui {

enum class EntryKind { folder, dicom_folder, volume, scene, other };

struct BrowserEntry {
    std::string name;
    EntryKind kind = EntryKind::other;
    std::uint64_t bytes = 0;  // a file's size (0 for folders, or when it cannot be read)
};

// What a file is by its name: a volume the loaders read (.nrrd .nhdr .nii[.gz] .hdr .img[.gz]
// .mha .mhd .dcm .tif[f] .raw), a scene (.vseeds.json), or other.
EntryKind kind_of_file(const std::string& name);

// The folder's entries, folders first, then files (with their sizes), each group in natural order; hidden ones
// left out, and with `all_files` false only volumes and scenes. A folder holding DICOM slices
// is a dicom_folder (opened as one volume). Throws std::runtime_error naming an unreadable folder.
std::vector<BrowserEntry> list_folder(const std::string& folder, bool all_files);

// Places to start from: the home and working folders and the folders of recent files, without duplicates or missing folders.
std::vector<std::string> browser_places(const std::vector<std::string>& recent, const std::string& working_folder);

}  // namespace vs::ui
