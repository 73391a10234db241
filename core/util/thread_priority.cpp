// Nice values per thread, the way Linux keeps them (setpriority on a thread id).
#include "thread_priority.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include <sys/resource.h>
#include <unistd.h>

namespace vs {

void set_this_thread_nice(int nice) { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), nice); }

void set_process_nice(int nice) {
    if (nice < 0 || nice > 19)
        throw std::invalid_argument("a nice value is 0 (normal) to 19 (lowest), not " + std::to_string(nice));
    std::error_code ec;
    for (std::filesystem::directory_iterator it("/proc/self/task", ec), end; !ec && it != end; it.increment(ec)) {
        try {
            setpriority(PRIO_PROCESS, static_cast<id_t>(std::stoul(it->path().filename().string())), nice);
        } catch (const std::exception&) {  // not a thread id: nothing to set
        }
    }
    set_this_thread_nice(nice);  // without /proc, at least the caller and what it starts
}

}  // namespace vs
