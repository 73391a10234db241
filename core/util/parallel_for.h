// The core's one way to run a loop in parallel: oneTBB, or plain threads in a TSan build.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#if defined(__SANITIZE_THREAD__)
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>
#endif

namespace vs {

using IndexRange = tbb::blocked_range<int>;

#if defined(__SANITIZE_THREAD__)
// ThreadSanitizer cannot see inside Debian's libtbb.so, which is not built with
// -fsanitize=thread: it misses the happens-before edges of every parallel_for's spawn and join
// and the reuse of TBB's pooled task memory, and reports hundreds of races in TBB's own
// bookkeeping, which no suppression can hide without hiding ours as well. A TSan build
// therefore runs the same loop bodies on std::threads, whose creation and join TSan
// understands, so every report it makes is about our code. Pieces are handed out through an
// atomic counter, as TBB's stealing would, and an exception from a body is rethrown here, as
// TBB does.
inline void parallel_for_range(const IndexRange& range, const auto& body) {
    const int n = range.end() - range.begin();
    if (n <= 0) return;
    const int threads = int(std::max(2u, std::thread::hardware_concurrency()));
    const int piece = std::max<int>(int(range.grainsize()), (n + 4 * threads - 1) / (4 * threads));
    std::atomic<int> next{range.begin()};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto work = [&] {
        try {
            for (int b; (b = next.fetch_add(piece)) < range.end();)
                body(IndexRange(b, std::min(b + piece, range.end())));
        } catch (...) {
            const std::lock_guard lock(failure_mutex);
            if (!failure) failure = std::current_exception();
        }
    };
    std::vector<std::thread> helpers;
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
    for (std::thread& helper : helpers) helper.join();
    if (failure) std::rethrow_exception(failure);
}
#else
// body(part) over parts of range, as tbb::parallel_for(range, body).
inline void parallel_for_range(const IndexRange& range, const auto& body) {
    tbb::parallel_for(range, body);
}
#endif

// body(i) for every i in [begin, end), as tbb::parallel_for(begin, end, body).
inline void parallel_for(int begin, int end, const auto& body) {
    parallel_for_range(IndexRange(begin, end), [&](const IndexRange& part) {
        for (int i = part.begin(); i != part.end(); ++i) body(i);
    });
}

}  // namespace vs
