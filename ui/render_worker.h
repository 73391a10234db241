// The explorer's render thread: renders the newest scene snapshot, cancelling stale ones, and
// hands progressive levels back through a mailbox the UI polls once a frame.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/render/renderer.h"

namespace vs::ui {

// What the worker has produced since the UI last looked: the image so far (a private copy)
// and the union of every rectangle that changed, so a missed level is never lost.
struct RenderUpdate {
    std::uint64_t version = 0;
    std::shared_ptr<const Image> image;  // null when only an error is reported
    Rect dirty;
    int stride = 1;
    bool finished = false;
    RenderStats stats;   // valid when finished
    std::string error;   // the scene could not be rendered
};

class RenderWorker {
public:
    RenderWorker();
    ~RenderWorker();
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    // Queues a snapshot, replacing any queued one, and cancels an older render in flight.
    void submit(std::shared_ptr<const Scene> scene, std::uint64_t version);
    // Never blocks on a render: the lock is only held while the mailbox is swapped.
    std::optional<RenderUpdate> take();
    // Nothing queued, nothing rendering, nothing waiting in the mailbox.
    bool idle() const;
    // True while a render is in flight.
    bool busy() const;

private:
    void run();
    void post(RenderUpdate update);

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::shared_ptr<const Scene> queued_;
    std::uint64_t queued_version_ = 0;
    std::uint64_t running_version_ = 0;
    bool running_ = false;
    bool quit_ = false;
    std::optional<RenderUpdate> mailbox_;
    CancelToken cancel_;
    RenderCaches caches_;  // touched by the worker thread only
    std::thread thread_;   // last: starts after everything it uses exists
};

}  // namespace vs::ui
