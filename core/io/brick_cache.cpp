// Writing, checking and mapping brick cache files: POSIX calls, as in core/util/atomic_file, so each failing step says why.
#include "brick_cache.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/mapped_voxels.h"
#include "core/util/atomic_file.h"
#include "core/util/mapped_file.h"

namespace vs::io {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'V', 'S', 'B', 'R', 'I', 'C', 'K', 'S'};
constexpr std::uint32_t kVersion = 1;
// The header takes one page, so the bricks start page-aligned in the file and in the map.
constexpr std::size_t kHeaderBytes = 4096;

// What a cache file says it holds and where it came from; a field-for-field match with the
// source as it is now means the file can be reused.
struct Header {
    char magic[8];
    std::uint32_t version, brick;
    std::int32_t dims[3];
    std::uint32_t type;
    std::uint64_t source_size, source_inode, source_offset, payload_bytes;
    std::int64_t source_mtime_ns;
    bool operator==(const Header&) const = default;
};
static_assert(sizeof(Header) <= kHeaderBytes);

std::runtime_error failure(const std::string& step) { return std::runtime_error(step + ": " + std::strerror(errno)); }

// The header the cache file of `volume`, mapped from `map`, must have.
Header expected_header(const Volume& volume, const MappedFile& map) {
    struct stat st {};
    if (::stat(map.path().c_str(), &st) != 0) throw failure("the source " + map.path() + " cannot be examined");
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.version = kVersion;
    h.brick = VoxelBricks::kBrick;
    h.dims[0] = volume.nx(), h.dims[1] = volume.ny(), h.dims[2] = volume.nz();
    h.type = std::uint32_t(volume.voxels().type());
    h.source_size = std::uint64_t(st.st_size);
    h.source_inode = std::uint64_t(st.st_ino);
    h.source_offset = map.offset();
    h.payload_bytes = VoxelBricks::element_count(volume.dims()) * storage_type_size(volume.voxels().type());
    h.source_mtime_ns = std::int64_t(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
    return h;
}

// The cache file's header if it has a whole one and the file is as long as it says; else
// nothing (absent, short or corrupt).
std::optional<Header> read_header(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    Header h{};
    struct stat st {};
    const bool whole = ::pread(fd, &h, sizeof h, 0) == ssize_t(sizeof h) && ::fstat(fd, &st) == 0;
    ::close(fd);
    if (!whole || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 ||
        std::uint64_t(st.st_size) != kHeaderBytes + h.payload_bytes)
        return std::nullopt;
    return h;
}

VoxelBricks map_bricks(const Volume& volume, const std::string& path, std::uint64_t payload) {
    const std::shared_ptr<const MappedFile> map = MappedFile::open(path, kHeaderBytes, std::size_t(payload));
    return VoxelBricks::borrowed(volume.voxels().type(), volume.dims(), map->data(), map);
}

// Builds the bricks into a temporary beside `path`, header last, then renames it over `path`.
// Space is reserved first (posix_fallocate), so a full disk fails here rather than as SIGBUS
// while writing through the map. Any failure removes the temporary and throws.
void write_cache_file(const Volume& volume, const Header& header, const std::string& path,
                      const BrickBuildControl& control) {
    const std::string tmp = atomic_temporary_name(path, long(::getpid()));
    int fd = ::open(tmp.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw failure("cannot create " + tmp);
    void* map = MAP_FAILED;
    const std::size_t total = kHeaderBytes + header.payload_bytes;
    try {
        if (const int e = ::posix_fallocate(fd, 0, off_t(total)); e != 0) {
            errno = e;
            throw failure("cannot reserve " + std::to_string(total) + " bytes for " + tmp);
        }
        map = ::mmap(nullptr, total, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
        if (map == MAP_FAILED) throw failure("cannot map " + tmp);
        VoxelBricks::fill(volume.voxels(), volume.dims(), static_cast<char*>(map) + kHeaderBytes, control);
        if (::msync(map, total, MS_SYNC) != 0) throw failure("cannot write " + tmp);
        ::munmap(map, total);
        map = MAP_FAILED;
        // The header goes last: a file cut short by a crash has none, and is rebuilt.
        if (::pwrite(fd, &header, sizeof header, 0) != ssize_t(sizeof header) || ::fdatasync(fd) != 0)
            throw failure("cannot write the header of " + tmp);
        const int closed = ::close(fd);
        fd = -1;  // closed either way: its number may be another thread's file now
        if (closed != 0) throw failure("cannot close " + tmp);
        if (::rename(tmp.c_str(), path.c_str()) != 0) throw failure("cannot rename " + tmp + " to " + path);
    } catch (...) {
        if (map != MAP_FAILED) ::munmap(map, total);
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        throw;
    }
}

}  // namespace

std::string brick_cache_folder() {
    if (const char* own = std::getenv("VSEEDS_BRICK_CACHE"); own && *own) return own;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "vseeds" / "bricks").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (fs::path(home) / ".cache" / "vseeds" / "bricks").string();
    return {};
}

std::string brick_cache_path(const std::string& folder, const std::string& source, std::uint64_t offset) {
    std::error_code ec;
    fs::path absolute = fs::weakly_canonical(fs::absolute(source, ec), ec);
    if (absolute.empty()) absolute = source;
    std::ostringstream name;
    name << std::hex << std::setw(16) << std::setfill('0')
         << std::hash<std::string>{}(absolute.string() + "@" + std::to_string(offset)) << ".bricks";
    return (fs::path(folder) / name.str()).string();
}

CachedBricks cached_bricks(const Volume& volume, const std::string& folder, const BrickBuildControl& control) {
    CachedBricks out;
    const std::shared_ptr<const MappedFile> source = mapped_file_of(volume);
    if (!source || folder.empty()) {
        out.bricks = VoxelBricks::build(volume.voxels(), volume.dims(), control);
        return out;
    }
    std::string path;
    try {
        if (const auto changed = source->changed_on_disk())
            throw std::runtime_error("the source changed on disk since it was opened (" + *changed + ")");
        const Header want = expected_header(volume, *source);
        path = brick_cache_path(folder, source->path(), source->offset());
        if (const std::optional<Header> have = read_header(path); have && *have == want) {
            out.bricks = map_bricks(volume, path, want.payload_bytes);
            out.reused = out.mapped = true;
            return out;
        }
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec) throw std::runtime_error("cannot create the folder " + folder + ": " + ec.message());
        write_cache_file(volume, want, path, control);
        out.bricks = map_bricks(volume, path, want.payload_bytes);
        out.mapped = true;
    } catch (const RenderCancelled&) {
        throw;
    } catch (const std::exception& e) {
        out.note = std::string("brick cache file not used, bricks kept in memory instead: ") + e.what();
        out.bricks = VoxelBricks::build(volume.voxels(), volume.dims(), control);
    }
    return out;
}

}  // namespace vs::io
