// What a client sent, read on a thread of its own so that reading never waits on a render:
// every scene, edit or bye that arrives cancels the render in flight (newest wins).
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/util/cancel.h"
#include "ui/remote/frame_io.h"

namespace vs::server {

// How long the rest of a frame may take once its first byte has come.
inline constexpr int kFrameTimeoutMs = 30000;

// Questions that do not change the picture (volume_info and protocol 2's slice, probe, pick,
// volume_facts, focus_maps, list_files, read_scene): they let the render in flight finish, and
// may be answered between its levels.
bool is_query(const std::string& type);

struct Inbound {
    enum Kind { frame, invalid, closed } kind = frame;
    Frame message;        // kind == frame
    std::string problem;  // kind == invalid: why the frame broke the protocol
};

class ClientInbox {
public:
    // Starts reading `fd`; `cancel` is the token of the session's renders.
    ClientInbox(int fd, const FrameLimits& limits, CancelToken& cancel);
    // Stops reading (shuts the socket for reading) and joins the thread.
    ~ClientInbox();
    ClientInbox(const ClientInbox&) = delete;
    ClientInbox& operator=(const ClientInbox&) = delete;

    // The next message, waiting for one when `wait`; nothing when none is queued and not `wait`.
    std::optional<Inbound> next(bool wait);
    // The next message, waiting up to `ms` for one; nothing when none came.
    std::optional<Inbound> next_within(int ms);

    // The first queued message when it is a query (nothing sent before it waits), else nothing:
    // answered at once, it sees the scene every message before it made.
    std::optional<Frame> next_query();

    // Resets the cancel token for a new render, unless a message is queued (which would have
    // cancelled it): returns false then, and the caller reads the queue first. Atomic with
    // the reader's queue-then-cancel, so no message's cancel is lost.
    bool start_render();
    // As start_render, for an idle-time completion of the cache: until end_completion() every
    // message cancels it, questions too, since the client is no longer idle.
    bool start_completion();
    void end_completion();

    // Waits up to `ms` for the client to close its side (after ours was shut for writing), so
    // the close that follows sends no reset that could discard what the client has not read.
    void wait_for_close(int ms);

private:
    void read_loop();
    void push(Inbound in, bool cancels);

    int fd_;
    FrameLimits limits_;
    CancelToken& cancel_;
    std::mutex mutex_;
    std::condition_variable arrived_;
    std::deque<Inbound> queue_;
    bool stopped_ = false;  // the reader met the end of the stream
    bool any_cancels_ = false;  // a completion runs: questions cancel it too
    std::thread reader_;
};

}  // namespace vs::server
