// Writing files atomically: temporaries beside the targets, checked at every step, then renames.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vs {

// A failure to write one file of a StagedFiles set: what() is the cause ("cannot be written: No
// space left on device", "is a folder, not a file", ...), which callers prefix with the file's
// name; path() says which file it was.
class FileWriteError : public std::runtime_error {
public:
    FileWriteError(std::string path, const std::string& cause) : std::runtime_error(cause), path_(std::move(path)) {}
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// Files written together, all or none: stage() writes each file's whole content to a temporary
// beside its target (checked at every step: open, each write, fsync, close), and only commit()
// renames them onto their targets. A set that is destroyed uncommitted removes its temporaries,
// so a failure while staging (a full disk, an output that is a device) leaves every target as it
// was. If a rename fails part way, commit() undoes the renames it made: a file that did not exist
// is removed and a replaced one gets its old content back (kept as a hard link until the commit
// ends). A symbolic link is followed (its target is replaced, the link stays), an existing file
// keeps its permission bits, temporaries left by a process that was killed while writing the same
// file are removed, and a path staged twice keeps its last content.
class StagedFiles {
public:
    StagedFiles() = default;
    StagedFiles(const StagedFiles&) = delete;
    StagedFiles& operator=(const StagedFiles&) = delete;
    ~StagedFiles();

    void stage(const std::string& path, std::string_view bytes);  // throws FileWriteError
    void commit();                                                 // throws FileWriteError

private:
    struct Entry {
        std::string path, target, temporary;
    };
    void discard(Entry& e);
    std::vector<Entry> entries_;
};

// One file of its own set: the target is either the old file or the complete new one, never
// half of it, even on a full disk or a crash. Throws FileWriteError.
void write_file_atomically(const std::string& path, std::string_view bytes);

// The temporary the writers use for `path` in process `pid` (for tests): a hidden name in the
// same folder, shortened so that it fits the file system's name limit.
std::string atomic_temporary_name(const std::string& path, long pid);

}  // namespace vs
