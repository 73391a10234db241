// The one atomic writer of the project: POSIX calls, because iostreams report neither which step
// failed nor errno, and cannot fsync; a stream that "succeeded" on a full disk left empty files.
#include "atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vs {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTmpTag = ".vseeds-tmp-";
constexpr std::size_t kNameMax = 255;  // NAME_MAX of every file system we write to

constexpr const char* kBackupTag = ".old";  // a replaced file's old content during a commit

FileWriteError failure(const std::string& path, const std::string& step) {
    return FileWriteError(path, step + ": " + std::strerror(errno));
}

// The file that is really replaced: a symbolic link's target (resolved against the link's
// folder), so writing through a link keeps the link.
fs::path resolve_links(fs::path target) {
    std::error_code ec;
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
        const fs::path next = fs::read_symlink(target, ec);
        if (ec) break;
        target = next.is_absolute() ? next : target.parent_path() / next;
    }
    return target;
}

// The prefix of every temporary for `name`, cut so that prefix + pid fits in kNameMax bytes.
std::string temporary_prefix(const std::string& name) {
    const std::size_t room = kNameMax - 1 - std::strlen(kTmpTag) - 20;
    return "." + name.substr(0, room) + kTmpTag;
}

// Removes temporaries (and kept old contents) of this file whose writer no longer runs (killed
// mid-write or mid-commit).
void remove_stale_temporaries(const fs::path& target) {
    const std::string prefix = temporary_prefix(target.filename().string());
    std::error_code ec;
    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        char* rest = nullptr;
        const long pid = std::strtol(name.c_str() + prefix.size(), &rest, 10);
        if (pid <= 0 || (*rest != '\0' && std::strcmp(rest, kBackupTag) != 0)) continue;
        if (pid != ::getpid() && ::kill(pid_t(pid), 0) == 0) continue;  // another writer at work
        if (pid != ::getpid() && errno != ESRCH) continue;
        std::error_code ignore;
        fs::remove(it->path(), ignore);
    }
}

void write_all(const std::string& path, int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw failure(path, "cannot be written");
        if (n == 0) {
            errno = ENOSPC;
            throw failure(path, "cannot be written");
        }
        bytes.remove_prefix(std::size_t(n));
    }
}

}  // namespace

std::string atomic_temporary_name(const std::string& path, long pid) {
    const fs::path target(path);
    return (target.parent_path() / (temporary_prefix(target.filename().string()) + std::to_string(pid))).string();
}

StagedFiles::~StagedFiles() {
    for (Entry& e : entries_) discard(e);
}

void StagedFiles::discard(Entry& e) {
    if (!e.temporary.empty()) ::unlink(e.temporary.c_str());
    e.temporary.clear();
}

void StagedFiles::stage(const std::string& path, std::string_view bytes) {
    fs::path target = resolve_links(fs::path(path));
    struct stat existing {};
    const bool exists = ::stat(target.c_str(), &existing) == 0;
    // A link loop (ELOOP), a folder we may not search (EACCES): renaming over the path would
    // replace what is there without knowing what it is.
    if (!exists && errno != ENOENT) throw failure(path, "cannot be written");
    if (exists && S_ISDIR(existing.st_mode)) throw FileWriteError(path, "is a folder, not a file");
    if (exists && !S_ISREG(existing.st_mode)) throw FileWriteError(path, "is not a regular file");
    std::error_code ec;
    if (const fs::path canonical = fs::weakly_canonical(target, ec); !ec) target = canonical;
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if (it->target == target.string()) {  // staged before: the last content wins
            discard(*it);
            entries_.erase(it);
            break;
        }
    remove_stale_temporaries(target);

    const std::string tmp = atomic_temporary_name(target.string(), ::getpid());
    ::unlink(tmp.c_str());  // our own leftover from an earlier failed attempt
    const mode_t mode = exists ? (existing.st_mode & 07777) : 0666;
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd < 0) throw failure(path, "cannot be written");
    try {
        write_all(path, fd, bytes);
        // open() applied the umask; an existing file keeps exactly its own bits.
        if (exists && ::fchmod(fd, mode) != 0) throw failure(path, "cannot keep its permissions");
        if (::fsync(fd) != 0) throw failure(path, "cannot be written");
    } catch (...) {
        ::close(fd);
        ::unlink(tmp.c_str());
        throw;
    }
    if (::close(fd) != 0) {
        const auto error = failure(path, "cannot be written");
        ::unlink(tmp.c_str());
        throw error;
    }
    entries_.push_back({path, target.string(), tmp});
}

void StagedFiles::commit() {
    // Each replaced file's old content, kept under a second name until every rename succeeded.
    struct Done {
        const Entry* entry;
        std::string backup;  // empty: nothing to restore
        bool existed;
    };
    std::vector<Done> done;
    for (Entry& e : entries_) {
        struct stat st {};
        const bool existed = ::stat(e.target.c_str(), &st) == 0;
        std::string backup = e.temporary + kBackupTag;
        ::unlink(backup.c_str());
        if (!existed || ::link(e.target.c_str(), backup.c_str()) != 0) backup.clear();
        if (::rename(e.temporary.c_str(), e.target.c_str()) == 0) {
            e.temporary.clear();
            done.push_back({&e, std::move(backup), existed});
            continue;
        }
        const FileWriteError error = failure(e.path, "cannot be replaced");
        if (!backup.empty()) ::unlink(backup.c_str());
        for (auto d = done.rbegin(); d != done.rend(); ++d) {
            if (!d->backup.empty()) ::rename(d->backup.c_str(), d->entry->target.c_str());
            else if (!d->existed) ::unlink(d->entry->target.c_str());
        }
        for (Entry& rest : entries_) discard(rest);
        entries_.clear();
        throw error;
    }
    for (const Done& d : done)
        if (!d.backup.empty()) ::unlink(d.backup.c_str());
    entries_.clear();
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    StagedFiles file;
    file.stage(path, bytes);
    file.commit();
}

}  // namespace vs
