// The folders a server shows its clients' file browser: everything below one root folder and
// nothing outside it, whatever `..` or symbolic links a client's path holds.
#pragma once

#include <string>

#include "ui/remote/file_messages.h"

namespace vs::server {

class ServedFiles {
public:
    // `root` must be a folder; it is canonicalised (symbolic links resolved) once, here. Throws
    // std::runtime_error naming it otherwise.
    explicit ServedFiles(const std::string& root);
    const std::string& root() const { return root_; }

    // The canonical path `path` names (absolute, or relative to the root; empty: the root),
    // when it exists and is the root or below it. Throws std::runtime_error saying why not:
    // a path that leaves the root (by `..` or a link leading outside) is refused with the root
    // named, so the user sees where the server's browser ends.
    std::string resolve(const std::string& path) const;

    // The folder `request.path` names, listed as the explorer lists its own (list_folder).
    // Names that are not valid UTF-8 are left out: JSON holds only UTF-8, and
    // an escaped name would not name the file when it comes back.
    ServerFolder list(const FilesRequest& request) const;

private:
    std::string root_;
};

// The root a server lists by default: the folder that holds the volume or scene file it opened
// (for a folder of DICOM slices, the folder above it, so the folder itself is listed).
std::string default_files_root(const std::string& opened_path);

}  // namespace vs::server
