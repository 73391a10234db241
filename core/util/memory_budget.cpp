// Available memory from /proc/meminfo and the cgroup limit, the process's peak; memory messages.
#include "memory_budget.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <new>
#include <sstream>

namespace vs {
namespace {

std::optional<std::uint64_t> meminfo_available() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kb = 0;
    std::string unit;
    while (in >> key >> kb) {
        std::getline(in, unit);
        if (key == "MemAvailable:") return kb * 1024;
    }
    return std::nullopt;
}

// cgroup v2: memory.max is "max" or a byte count; memory.current what the group uses now.
std::optional<std::uint64_t> cgroup_headroom() {
    std::ifstream max_in("/sys/fs/cgroup/memory.max"), cur_in("/sys/fs/cgroup/memory.current");
    std::string max_text;
    std::uint64_t current = 0;
    if (!(max_in >> max_text) || max_text == "max" || !(cur_in >> current)) return std::nullopt;
    std::uint64_t limit = 0;
    std::istringstream parse(max_text);
    if (!(parse >> limit)) return std::nullopt;
    return limit > current ? limit - current : 0;
}

}  // namespace

long long peak_rss_bytes() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return -1;
    return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

std::optional<std::uint64_t> available_memory_bytes() {
    const auto mem = meminfo_available();
    const auto group = cgroup_headroom();
    if (mem && group) return std::min(*mem, *group);
    return mem ? mem : group;
}

std::uint64_t default_cache_budget(std::optional<std::uint64_t> available, std::uint64_t already_held) {
    // Half, so the volume, the image and the rest of the machine keep the other half.
    if (!available) return std::uint64_t(2048) << 20;
    return (*available + already_held) / 2;
}

bool gradient_cells_fit(std::uint64_t voxels, std::optional<std::uint64_t> available) {
    constexpr std::uint64_t kCellBytes = 8, kMaxCellBytes = std::uint64_t(2) << 30;
    const std::uint64_t bytes = voxels * kCellBytes;
    return bytes <= kMaxCellBytes && (!available || bytes <= *available / 4);
}

std::string format_bytes(std::uint64_t bytes) {
    static constexpr const char* kUnits[] = {"bytes", "KB", "MB", "GB", "TB", "PB", "EB"};
    double value = double(bytes);
    int unit = 0;
    while (value >= 1000.0 && unit < 6) {
        value /= 1000.0;
        ++unit;
    }
    char text[32];
    if (unit == 0) std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
    else std::snprintf(text, sizeof text, value < 10.0 ? "%.1f %s" : "%.0f %s", value, kUnits[unit]);
    return text;
}

std::optional<std::string> memory_shortfall(std::uint64_t needed, std::uint64_t available,
                                            const std::string& what) {
    if (needed <= available) return std::nullopt;
    return what + " needs about " + format_bytes(needed) + " of memory, but only " +
           format_bytes(available) + " is available";
}

std::optional<std::string> memory_shortfall(std::uint64_t needed, const std::string& what) {
    const auto available = available_memory_bytes();
    if (!available) return std::nullopt;
    return memory_shortfall(needed, *available, what);
}

std::string error_message(const std::exception& e) {
    if (dynamic_cast<const std::bad_alloc*>(&e) == nullptr) return e.what();
    std::string m = "out of memory";
    if (const auto available = available_memory_bytes())
        m += " (" + format_bytes(*available) + " is available now)";
    return m + "; try a smaller volume or image, or close other programs";
}

}  // namespace vs
