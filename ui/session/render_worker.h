// The explorer's local render thread: renders the newest request, cancelling stale ones, and
// hands progressive levels back through a mailbox the UI polls once a frame. Idle after a final
// image whose scene asks for it (sampling.complete_when_idle), it completes the sample cache.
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
#include "worker.h"

namespace vs::ui {

// vs::render's signature; tests substitute one that pauses, to order events between threads.
using RenderFunction = std::function<RenderResult(const Scene&, const VolumePtr&, RenderCaches&, const CancelToken&,
                                                  const LevelCallback&, const RenderPolicy&)>;

class RenderWorker : public Worker {
public:
    // How long the worker waits after a final image before it completes the cache.
    static constexpr std::chrono::milliseconds kIdleDelay{300};

    explicit RenderWorker(RenderFunction render_function = &vs::render,
                          std::chrono::milliseconds idle_delay = kIdleDelay);
    ~RenderWorker() override;  // cancels a render in flight and waits for the thread
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    void submit(RenderRequest request) override;
    // Never blocks on a render: the lock is only held while the mailbox is swapped.
    std::optional<RenderUpdate> take() override;
    // Completing the cache in the background counts as idle: it stops the moment a request comes.
    bool idle() const override;
    // Finished idle-time completions (for tests), and the last one.
    std::uint64_t completions() const;
    std::optional<CompletionReport> last_completion() const override;
    bool busy() const override;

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
