// The explorer's render thread: renders the newest request, cancelling stale ones, and hands
// progressive levels back through a mailbox the UI polls once a frame. Idle after a final image
// whose scene asks for it (sampling.complete_when_idle), it completes the sample cache.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <tbb/task_arena.h>

#include "core/render/renderer.h"

namespace vs::ui {

// What to render: the user's scene as it was published, how to render it, and which
// publication it is (versions only grow; a newer one makes every older one stale).
struct RenderRequest {
    std::shared_ptr<const Scene> scene;
    VolumePtr volume;  // the volume scene->volume names
    RenderPolicy policy;
    std::uint64_t version = 0;
};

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

// The last idle-time completion of the cache that ran to its end.
struct CompletionReport {
    std::uint64_t version = 0;  // the request whose cache it completed
    std::uint64_t samples = 0;
    double ms = 0.0;
    std::size_t cache_bytes = 0;  // the cache's size after it
};

// vs::render's signature; tests substitute one that pauses, to order events between threads.
using RenderFunction = std::function<RenderResult(const Scene&, const VolumePtr&, RenderCaches&, const CancelToken&,
                                                  const LevelCallback&, const RenderPolicy&)>;

class RenderWorker {
public:
    // How long the worker waits after a final image before it completes the cache.
    static constexpr std::chrono::milliseconds kIdleDelay{300};

    explicit RenderWorker(RenderFunction render_function = &vs::render,
                          std::chrono::milliseconds idle_delay = kIdleDelay);
    ~RenderWorker();  // cancels a render in flight and waits for the thread
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    // Queues a request, replacing any queued one, and cancels an older render in flight.
    void submit(RenderRequest request);
    // Never blocks on a render: the lock is only held while the mailbox is swapped.
    std::optional<RenderUpdate> take();
    // Nothing queued, nothing rendering, nothing waiting in the mailbox (completing the
    // cache in the background counts as idle: it stops the moment a request comes).
    bool idle() const;
    // Finished idle-time completions (for tests), and the last one.
    std::uint64_t completions() const;
    std::optional<CompletionReport> last_completion() const;
    // True while a render is queued or in flight.
    bool busy() const;

private:
    void run();
    // True when it finished with an image.
    bool render_one(const RenderRequest& request);
    // After `request` finished: once nothing new came for the idle delay, completes the cache for
    // it until it is done or a request cancels it.
    void complete_while_idle(tbb::task_arena& arena, const RenderRequest& request);
    void post(RenderUpdate update);

    RenderFunction render_function_;
    const std::chrono::milliseconds idle_delay_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<RenderRequest> queued_;
    std::uint64_t running_version_ = 0;
    bool running_ = false;
    bool completing_ = false;
    std::uint64_t completions_ = 0;
    std::optional<CompletionReport> last_completion_;
    bool quit_ = false;
    std::optional<RenderUpdate> mailbox_;
    CancelToken cancel_;
    RenderCaches caches_;  // touched by the worker thread only
    std::thread thread_;   // last: starts after everything it uses exists
};

}  // namespace vs::ui
