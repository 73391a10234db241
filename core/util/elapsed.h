// Milliseconds elapsed on the steady clock: the one way every timing the project reports is taken.
#pragma once

#include <chrono>

namespace vs {

using SteadyClock = std::chrono::steady_clock;

// Milliseconds from `start` to now.
inline double ms_since(SteadyClock::time_point start) {
    return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

}  // namespace vs
