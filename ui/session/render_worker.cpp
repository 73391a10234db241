// The render thread's loop: take the newest request, render it through vs::render, post levels.
#include "render_worker.h"

#include <exception>

#include <sys/resource.h>
#include <unistd.h>

#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

#include "core/util/memory_budget.h"

namespace vs::ui {
namespace {

// Render threads run at a lower priority (nice 10) than the UI thread, so on a machine with
// few cores the UI keeps its display rate while the renderer takes whatever is left.
void lower_this_thread_priority() { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10); }

class LowPriorityObserver : public tbb::task_scheduler_observer {
public:
    explicit LowPriorityObserver(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) { observe(true); }
    // Unregistered here, before this class is gone: oneTBB may still call on_scheduler_entry
    // while the base destructor runs (a race on the vptr, which TSan reports).
    ~LowPriorityObserver() override { observe(false); }
    void on_scheduler_entry(bool) override { lower_this_thread_priority(); }
};

}  // namespace

RenderWorker::RenderWorker(RenderFunction render_function)
    : render_function_(std::move(render_function)), thread_([this] { run(); }) {}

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
        if (running_ && running_version_ < request.version) cancel_.cancel();
        queued_ = std::move(request);
    }
    wake_.notify_all();
}

std::optional<RenderUpdate> RenderWorker::take() {
    std::lock_guard lock(mutex_);
    std::optional<RenderUpdate> out;
    out.swap(mailbox_);
    return out;
}

bool RenderWorker::idle() const {
    std::lock_guard lock(mutex_);
    return !queued_ && !running_ && !mailbox_;
}

bool RenderWorker::busy() const {
    std::lock_guard lock(mutex_);
    return running_ || queued_;
}

void RenderWorker::post(RenderUpdate update) {
    std::lock_guard lock(mutex_);
    if (mailbox_ && mailbox_->image) {
        if (!update.image) {
            // An error report must not drop pixels the UI has not uploaded yet.
            update.image = mailbox_->image;
            update.dirty = mailbox_->dirty;
        } else if (mailbox_->image->width != update.image->width || mailbox_->image->height != update.image->height) {
            update.dirty = update.image->bounds();  // a new size replaces the texture whole
        } else {
            update.dirty = update.dirty.united(mailbox_->dirty);
        }
    }
    mailbox_ = std::move(update);
}

void RenderWorker::render_one(const RenderRequest& request) {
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
        return;  // a newer request (or shutdown) replaced it: it is never reported as finished
    } catch (const std::exception& e) {
        final_update.finished = true;
        final_update.error = error_message(e);
    }
    post(std::move(final_update));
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
        arena.execute([&] { render_one(request); });
        std::lock_guard lock(mutex_);
        running_ = false;
    }
}

}  // namespace vs::ui
