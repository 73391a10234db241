// The render thread's loop: take the newest request, render it through vs::render, post levels.
#include "render_worker.h"

#include <exception>

#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

#include "core/render/cache_completion.h"
#include "core/util/memory_budget.h"
#include "core/util/thread_priority.h"

namespace vs::ui {
namespace {

// Render threads run at a lower priority than the UI thread (render_nice).
void lower_this_thread_priority() { set_this_thread_nice(render_nice); }

class LowPriorityObserver : public tbb::task_scheduler_observer {
public:
    explicit LowPriorityObserver(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) { observe(true); }
    // Unregistered here, before this class is gone: oneTBB may still call on_scheduler_entry
    // while the base destructor runs (a race on the vptr, which TSan reports).
    ~LowPriorityObserver() override { observe(false); }
    void on_scheduler_entry(bool) override { lower_this_thread_priority(); }
};

}  // namespace

RenderWorker::RenderWorker(RenderFunction render_function, std::chrono::milliseconds idle_delay)
    : render_function_(std::move(render_function)), idle_delay_(idle_delay), thread_([this] { run(); }) {}

RenderWorker::~RenderWorker() {
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
        cancel_.cancel();
    }
    wake_.notify_all();
    thread_.join();
}

void RenderWorker::submit(RenderRequest request) {
    {
        std::lock_guard lock(mutex_);
        if ((running_ && running_version_ < request.version) || completing_) cancel_.cancel();
        queued_ = std::move(request);
    }
    wake_.notify_all();
}

std::optional<RenderUpdate> RenderWorker::take() {
    std::lock_guard lock(mutex_);
    return take_from_mailbox(mailbox_);
}

bool RenderWorker::idle() const {
    std::lock_guard lock(mutex_);
    return !queued_ && !running_ && !mailbox_;
}

bool RenderWorker::busy() const {
    std::lock_guard lock(mutex_);
    return running_ || queued_;
}

std::uint64_t RenderWorker::completions() const {
    std::lock_guard lock(mutex_);
    return completions_;
}

std::optional<CompletionReport> RenderWorker::last_completion() const {
    std::lock_guard lock(mutex_);
    return last_completion_;
}

void RenderWorker::post(RenderUpdate update) {
    std::lock_guard lock(mutex_);
    post_to_mailbox(mailbox_, std::move(update));
}

bool RenderWorker::render_one(const RenderRequest& request) {
    const std::uint64_t version = request.version;
    RenderUpdate final_update;
    final_update.version = version;
    try {
        RenderResult r = render_function_(*request.scene, request.volume, caches_, cancel_,
                                          [&](const Image& image, const LevelReport& level) {
                                              // A level finished after a newer request came is stale.
                                              if (cancel_.cancelled()) return;
                                              RenderUpdate u;
                                              u.version = version;
                                              u.image = std::make_shared<const Image>(image);
                                              u.dirty = level.dirty;
                                              u.stride = level.stride;
                                              post(std::move(u));
                                          },
                                          request.policy);
        final_update.image = std::make_shared<const Image>(std::move(r.image));
        // The levels already carried the pixels; the final post only reports the stats
        // (an "unchanged" render had no levels and changes nothing).
        final_update.dirty = r.stats.levels.empty() ? Rect{} : r.stats.levels.back().dirty;
        final_update.finished = true;
        final_update.stats = std::move(r.stats);
    } catch (const RenderCancelled&) {
        return false;  // a newer request (or shutdown) replaced it: it is never reported as finished
    } catch (const std::exception& e) {
        final_update.finished = true;
        final_update.error = error_message(e);
    }
    const bool ok = final_update.error.empty();
    post(std::move(final_update));
    return ok;
}

void RenderWorker::complete_while_idle(tbb::task_arena& arena, const RenderRequest& request) {
    if (!request.scene->sampling.complete_when_idle || !request.policy.use_cache) return;
    {
        std::unique_lock lock(mutex_);
        if (wake_.wait_for(lock, idle_delay_, [&] { return quit_ || queued_; })) return;
        completing_ = true;
        cancel_.reset();
    }
    CompletionStats done;
    try {
        arena.execute([&] { done = complete_sample_cache(*request.scene, request.volume, caches_, cancel_, request.policy); });
    } catch (const std::exception&) {
        // Out of memory or a volume gone bad: the cache stays as the render left it, which is
        // still valid; the next render reports whatever the problem is.
    }
    const std::size_t bytes = caches_.sample_cache_bytes();
    std::lock_guard lock(mutex_);
    completing_ = false;
    if (done.completed) {
        ++completions_;
        last_completion_ = CompletionReport{request.version, done.samples, done.ms, bytes};
    }
}

void RenderWorker::run() {
    lower_this_thread_priority();
    tbb::task_arena arena;
    LowPriorityObserver observer(arena);
    for (;;) {
        RenderRequest request;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return quit_ || queued_; });
            if (quit_) return;
            request = std::move(*queued_);
            queued_.reset();
            running_version_ = request.version;
            running_ = true;
            // Reset under the lock: a submit() between here and the render cancels it again.
            cancel_.reset();
        }
        bool finished = false;
        arena.execute([&] { finished = render_one(request); });
        {
            std::lock_guard lock(mutex_);
            running_ = false;
        }
        if (finished) complete_while_idle(arena, request);
    }
}

}  // namespace vs::ui
