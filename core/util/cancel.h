// A cancellation flag the renderer polls between tiles; the owner sets it to abandon a frame.
#pragma once

#include <atomic>

namespace vs {

class CancelToken {
public:
    void cancel() { flag_.store(true, std::memory_order_relaxed); }
    void reset() { flag_.store(false, std::memory_order_relaxed); }
    bool cancelled() const { return flag_.load(std::memory_order_relaxed); }

private:
    std::atomic<bool> flag_{false};
};

// Thrown out of render() when its token is cancelled; no partial frame escapes.
struct RenderCancelled {};

}  // namespace vs
