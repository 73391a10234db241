// A read-only memory map of a file (or a byte range of it) that survives the file shrinking under it.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace vs {

// Why a map could not be made. what() is "<file>: <problem>"; problem() is the sentence alone,
// for callers that name the file their own way (core/io's LoadContext::fail_in).
class MappedFileError : public std::runtime_error {
public:
    MappedFileError(const std::string& file, const std::string& problem)
        : std::runtime_error(file + ": " + problem), problem_(problem) {}
    const std::string& problem() const { return problem_; }

private:
    std::string problem_;
};

// `length` bytes of a file from byte `offset`, mapped read-only and private. The mapping
// itself starts at the page holding `offset`; data() points at `offset`.
//
// A file truncated while mapped makes reads past its new end raise SIGBUS. A process-wide
// handler (installed with the first map) catches a fault inside any live map, maps zero pages
// over the rest of that map so the read completes with zeros, and marks the map damaged(); a
// fault anywhere else keeps its old meaning (the previous handler, or the default: the process
// dies). A file replaced by rename keeps the old inode mapped, so its old data goes on being
// read; changed_on_disk() tells both cases apart from the file being as it was.
class MappedFile : public std::enable_shared_from_this<MappedFile> {
public:
    // Throws MappedFileError naming the file when it cannot be opened, is not a regular file,
    // holds fewer than offset + length bytes (checked before mapping, with both figures in the
    // message), when length is 0, or when mmap fails.
    static std::shared_ptr<const MappedFile> open(const std::string& path, std::uint64_t offset,
                                                  std::size_t length);
    // The whole file (which must not be empty).
    static std::shared_ptr<const MappedFile> open(const std::string& path);

    // The live map whose bytes contain `address`, if any (so that whoever holds only a pointer
    // into mapped data, a Volume's voxels, can ask about the file under it).
    static std::shared_ptr<const MappedFile> containing(const void* address);

    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const void* data() const { return data_; }
    std::size_t size() const { return length_; }
    std::uint64_t offset() const { return offset_; }
    const std::string& path() const { return path_; }

    // True once a read fell past the file's end (it shrank under the map): from that page on,
    // the map reads as zeros.
    bool damaged() const { return damaged_.load(std::memory_order_relaxed); }

    // A sentence for the user when the file is no longer what was mapped: it shrank under the
    // map (damaged), it was replaced (another inode at the path: the old data is still shown),
    // removed, or modified in place (size or modification time differ); else nothing.
    std::optional<std::string> changed_on_disk() const;

private:
    MappedFile() = default;
    friend struct MappedFileAccess;

    std::string path_;
    std::uint64_t offset_ = 0;
    std::size_t length_ = 0;
    const unsigned char* data_ = nullptr;
    // The whole mapping: page-aligned start and its length (what munmap and the handler use).
    unsigned char* map_begin_ = nullptr;
    std::size_t map_length_ = 0;
    std::atomic<bool> damaged_{false};
    int slot_ = -1;  // the SIGBUS registry entry
    // What the file was when mapped, for changed_on_disk().
    dev_t device_ = 0;
    ino_t inode_ = 0;
    std::uint64_t file_size_ = 0;
    timespec modified_{};
};

}  // namespace vs
