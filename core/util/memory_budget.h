// How much memory the machine can give us, and refusing work that would not fit before allocating.
#pragma once

#include <cstdint>
#include <exception>
#include <optional>
#include <string>

namespace vs {

// Bytes the kernel says can be allocated without swapping (MemAvailable in /proc/meminfo),
// lowered to what is left under the process's cgroup memory limit when there is one; nothing
// when neither can be read (then no estimate is refused).
std::optional<std::uint64_t> available_memory_bytes();

// This process's peak resident memory in bytes so far (getrusage's ru_maxrss); -1 when unknown.
long long peak_rss_bytes();

// The sample cache's budget when the scene sets none: half of the memory available now plus
// what the cache already holds (a refill frees that first, so counting it keeps the budget
// steady from render to render), or 2 GiB when the available memory cannot be read.
std::uint64_t default_cache_budget(std::optional<std::uint64_t> available, std::uint64_t already_held);

// Whether a volume of `voxels` keeps its gradients as compact cells (8 bytes per voxel, the
// fastest fetch) rather than computing them from the voxels on the fly: when the cells take at
// most 2 GiB and at most a quarter of the available memory (all of it when that is unknown).
// sampling.gradient_storage "auto" follows this; the memory check before loading counts the
// cells exactly when it is true.
bool gradient_cells_fit(std::uint64_t voxels, std::optional<std::uint64_t> available);

// "1.5 GB", "340 MB", "12 KB": sizes in messages, decimal units as `free -h --si` prints them.
std::string format_bytes(std::uint64_t bytes);

// A sentence saying that `what` needs about `needed` bytes but only `available` are available,
// when needed > available; else nothing. The available figure is a parameter so tests can pick it.
std::optional<std::string> memory_shortfall(std::uint64_t needed, std::uint64_t available,
                                            const std::string& what);
// The same against available_memory_bytes().
std::optional<std::string> memory_shortfall(std::uint64_t needed, const std::string& what);

// e.what(), except that std::bad_alloc (whose what() is "std::bad_alloc") becomes a sentence
// saying memory ran out and how much is available now.
std::string error_message(const std::exception& e);

}  // namespace vs
