// MappedFile: mmap with the size checked first, and the SIGBUS handler that turns a shrunk file into zeros.
#include "core/util/mapped_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <sstream>

namespace vs {

// The signal handler reaches the map's private fields through this (it is no member).
struct MappedFileAccess {
    static unsigned char* begin(const MappedFile& m) { return m.map_begin_; }
    static std::size_t length(const MappedFile& m) { return m.map_length_; }
    static void mark_damaged(const MappedFile& m) {
        const_cast<MappedFile&>(m).damaged_.store(true, std::memory_order_relaxed);
    }
};

namespace {

// The live maps, for the SIGBUS handler: a fixed array of atomic slots, because a handler may
// neither lock nor allocate. A volume is one map, so a few hundred slots are plenty; a slot's
// fields are written before its map is handed out and cleared before it is unmapped, so a
// fault inside a live map always finds its slot complete.
struct Slot {
    std::atomic<std::uintptr_t> begin{0};
    std::atomic<std::uintptr_t> end{0};
    std::atomic<const MappedFile*> owner{nullptr};
};
constexpr int kSlots = 512;
std::array<Slot, kSlots> g_slots;
// Registration and containing() take this lock; the handler never does.
std::mutex g_registry_mutex;

std::size_t g_page_size = 4096;  // set before the handler is installed (sysconf is not signal-safe)
struct sigaction g_previous_action {};

void forward_to_previous(int signal, siginfo_t* info, void* context) {
    if ((g_previous_action.sa_flags & SA_SIGINFO) && g_previous_action.sa_sigaction) {
        g_previous_action.sa_sigaction(signal, info, context);
        return;
    }
    if (g_previous_action.sa_handler != SIG_DFL && g_previous_action.sa_handler != SIG_IGN) {
        g_previous_action.sa_handler(signal);
        return;
    }
    // Not ours and nobody else's: restore the default action and re-raise, so the process dies
    // of SIGBUS as it would have without us (the signal is blocked until the handler returns,
    // then delivered with the default action).
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    sigemptyset(&default_action.sa_mask);
    sigaction(SIGBUS, &default_action, nullptr);
    raise(SIGBUS);
}

void on_sigbus(int signal, siginfo_t* info, void* context) {
    const int saved_errno = errno;
    const auto address = reinterpret_cast<std::uintptr_t>(info->si_addr);
    for (Slot& slot : g_slots) {
        const std::uintptr_t begin = slot.begin.load(std::memory_order_acquire);
        const std::uintptr_t end = slot.end.load(std::memory_order_acquire);
        if (begin == 0 || address < begin || address >= end) continue;
        const MappedFile* owner = slot.owner.load(std::memory_order_acquire);
        // Zero pages over the faulting page and everything after it in this map: a file that
        // shrank has lost its whole tail, so one call spares a signal per page. mmap is not on
        // POSIX's async-signal-safe list, but on Linux it is a plain system call with no
        // user-space state, so calling it here is safe.
        const std::uintptr_t page = address & ~std::uintptr_t(g_page_size - 1);
        void* zeros = mmap(reinterpret_cast<void*>(page), end - page, PROT_READ,
                           MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
        if (zeros == MAP_FAILED) break;  // cannot repair: die as without the handler
        if (owner) MappedFileAccess::mark_damaged(*owner);
        errno = saved_errno;
        return;  // the faulting read runs again and now reads a zero
    }
    errno = saved_errno;
    forward_to_previous(signal, info, context);
}

void install_handler_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        g_page_size = std::size_t(sysconf(_SC_PAGESIZE));
        struct sigaction action {};
        action.sa_sigaction = on_sigbus;
        action.sa_flags = SA_SIGINFO | SA_RESTART;
        sigemptyset(&action.sa_mask);
        sigaction(SIGBUS, &action, &g_previous_action);
    });
}

int register_map(const MappedFile* owner, std::uintptr_t begin, std::uintptr_t end) {
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    for (int n = 0; n < kSlots; ++n) {
        Slot& slot = g_slots[std::size_t(n)];
        if (slot.owner.load(std::memory_order_relaxed)) continue;
        slot.owner.store(owner, std::memory_order_release);
        slot.end.store(end, std::memory_order_release);
        slot.begin.store(begin, std::memory_order_release);
        return n;
    }
    return -1;
}

void unregister_map(int n) {
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    Slot& slot = g_slots[std::size_t(n)];
    slot.begin.store(0, std::memory_order_release);
    slot.end.store(0, std::memory_order_release);
    slot.owner.store(nullptr, std::memory_order_release);
}

// Closes the descriptor however open() leaves: the map keeps the file alive by itself.
struct FileDescriptor {
    int fd = -1;
    ~FileDescriptor() {
        if (fd >= 0) close(fd);
    }
};

std::string errno_text() { return std::strerror(errno); }

}  // namespace

std::shared_ptr<const MappedFile> MappedFile::open(const std::string& path) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) throw MappedFileError(path, "cannot be opened (" + errno_text() + ")");
    return open(path, 0, std::size_t(st.st_size));
}

std::shared_ptr<const MappedFile> MappedFile::open(const std::string& path, std::uint64_t offset,
                                                   std::size_t length) {
    install_handler_once();
    FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (file.fd < 0) throw MappedFileError(path, "cannot be opened for reading (" + errno_text() + ")");
    struct stat st {};
    if (fstat(file.fd, &st) != 0) throw MappedFileError(path, "cannot read its size (" + errno_text() + ")");
    if (!S_ISREG(st.st_mode)) throw MappedFileError(path, "not a regular file, so it cannot be mapped");
    if (length == 0) throw MappedFileError(path, "nothing to map (0 bytes)");
    // The size check comes before mmap, on the descriptor that will be mapped: a short file is
    // an error here, never a SIGBUS later.
    const auto size = std::uint64_t(st.st_size);
    if (offset > size || size - offset < length) {
        std::ostringstream m;
        m << "truncated data: needs " << length << " bytes from byte " << offset << " but the file holds " << size
          << " bytes";
        throw MappedFileError(path, m.str());
    }

    std::shared_ptr<MappedFile> map(new MappedFile());
    map->path_ = path;
    map->offset_ = offset;
    map->length_ = length;
    map->device_ = st.st_dev;
    map->inode_ = st.st_ino;
    map->file_size_ = size;
    map->modified_ = st.st_mtim;
    const std::uint64_t page = std::uint64_t(sysconf(_SC_PAGESIZE));
    const std::uint64_t aligned = offset - offset % page;
    map->map_length_ = std::size_t(offset - aligned) + length;
    void* address = mmap(nullptr, map->map_length_, PROT_READ, MAP_PRIVATE, file.fd, off_t(aligned));
    if (address == MAP_FAILED) throw MappedFileError(path, "cannot be mapped into memory (" + errno_text() + ")");
    map->map_begin_ = static_cast<unsigned char*>(address);
    map->data_ = map->map_begin_ + (offset - aligned);
    // Start reading ahead now, asynchronously, so the first pass over the data (the range and
    // histogram) finds most pages in memory. Not MADV_SEQUENTIAL: rays read it in any order
    // afterwards, and sequential mode lets the kernel drop pages right behind the reader.
    madvise(address, map->map_length_, MADV_WILLNEED);
    const auto begin = reinterpret_cast<std::uintptr_t>(address);
    map->slot_ = register_map(map.get(), begin, begin + map->map_length_);
    if (map->slot_ < 0) throw MappedFileError(path, "too many files are mapped at once (" + std::to_string(kSlots) + ")");
    return map;
}

MappedFile::~MappedFile() {
    // Unregister first: once the slot is clear, no fault can be charged to this map.
    if (slot_ >= 0) unregister_map(slot_);
    if (map_begin_) munmap(map_begin_, map_length_);
}

std::shared_ptr<const MappedFile> MappedFile::containing(const void* address) {
    const auto a = reinterpret_cast<std::uintptr_t>(address);
    std::lock_guard<std::mutex> lock(g_registry_mutex);
    for (const Slot& slot : g_slots) {
        const MappedFile* owner = slot.owner.load(std::memory_order_acquire);
        if (!owner || a < slot.begin.load() || a >= slot.end.load()) continue;
        // A map whose last owner is going away has a slot until its destructor takes the lock,
        // which it cannot while we hold it; lock() then gives nothing.
        return owner->weak_from_this().lock();
    }
    return nullptr;
}

std::optional<std::string> MappedFile::changed_on_disk() const {
    const std::string name = "the file " + path_;
    if (damaged()) return name + " shrank on disk while open (the missing part reads as zeros); reload it";
    struct stat st {};
    if (stat(path_.c_str(), &st) != 0) return name + " was removed while open (the old data is still shown)";
    if (st.st_dev != device_ || st.st_ino != inode_)
        return name + " was replaced on disk while open (the old data is still shown); reload it";
    // Shorter without a read past the new end (the render used copies of the voxels, such as the
    // gradient cells): nothing read as zeros yet, but the file lost its tail all the same.
    if (std::uint64_t(st.st_size) < file_size_)
        return name + " shrank on disk while open (the data read before is still shown); reload it";
    if (std::uint64_t(st.st_size) != file_size_ || st.st_mtim.tv_sec != modified_.tv_sec ||
        st.st_mtim.tv_nsec != modified_.tv_nsec)
        return name + " changed on disk while open; reload it";
    return std::nullopt;
}

}  // namespace vs
