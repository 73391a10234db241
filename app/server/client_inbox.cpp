// The reader thread of a session: frames in arrival order, and a cancel for each that
// supersedes the scene being rendered.
#include "client_inbox.h"

#include <cerrno>

#include <poll.h>
#include <sys/socket.h>

namespace vs::server {

ClientInbox::ClientInbox(int fd, const FrameLimits& limits, CancelToken& cancel)
    : fd_(fd), limits_(limits), cancel_(cancel), reader_([this] { read_loop(); }) {}

ClientInbox::~ClientInbox() {
    ::shutdown(fd_, SHUT_RD);  // wakes a recv() in progress with end of stream
    reader_.join();
}

bool is_query(const std::string& type) {
    return type == "volume_info" || type == "slice" || type == "probe" || type == "pick" || type == "volume_facts" ||
           type == "focus_maps" || type == "list_files" || type == "read_scene";
}

void ClientInbox::push(Inbound in, bool cancels) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(in));
    if (cancels || any_cancels_) cancel_.cancel();
    arrived_.notify_all();
}

void ClientInbox::read_loop() {
    for (;;) {
        // An idle client may wait as long as it likes between frames, but a frame once begun
        // must arrive whole in time: half a frame and then silence would hold the server.
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, -1) < 0 && errno == EINTR) continue;
        try {
            Frame f = read_frame(fd_, limits_, kFrameTimeoutMs);
            const std::string type = f.header["type"].get<std::string>();
            const bool cancels = !is_query(type);
            push({Inbound::frame, std::move(f), {}}, cancels);
        } catch (const FrameTimeout&) {
            push({Inbound::invalid, {}, "a frame begun did not arrive whole within " +
                                            std::to_string(kFrameTimeoutMs / 1000) + " s"}, true);
            break;
        } catch (const FrameError& e) {
            push({Inbound::invalid, {}, e.what()}, true);
            break;  // the session closes this client; what follows a bad frame is only drained
        } catch (const std::exception&) {  // ConnectionClosed, or no memory for a payload
            push({Inbound::closed, {}, {}}, true);
            break;
        }
    }
    char junk[4096];
    while (::recv(fd_, junk, sizeof junk, 0) > 0) {
    }
    std::lock_guard lock(mutex_);
    stopped_ = true;
    arrived_.notify_all();
}

void ClientInbox::wait_for_close(int ms) {
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, std::chrono::milliseconds(ms), [this] { return stopped_; });
}

std::optional<Inbound> ClientInbox::next(bool wait) {
    std::unique_lock lock(mutex_);
    if (wait) arrived_.wait(lock, [this] { return !queue_.empty(); });
    if (queue_.empty()) return std::nullopt;
    Inbound in = std::move(queue_.front());
    queue_.pop_front();
    return in;
}

std::optional<Inbound> ClientInbox::next_within(int ms) {
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, std::chrono::milliseconds(ms), [this] { return !queue_.empty(); });
    if (queue_.empty()) return std::nullopt;
    Inbound in = std::move(queue_.front());
    queue_.pop_front();
    return in;
}

std::optional<Frame> ClientInbox::next_query() {
    std::lock_guard lock(mutex_);
    if (queue_.empty() || queue_.front().kind != Inbound::frame || !is_query(queue_.front().message.header["type"]))
        return std::nullopt;
    Frame f = std::move(queue_.front().message);
    queue_.pop_front();
    return f;
}

bool ClientInbox::start_render() {
    std::lock_guard lock(mutex_);
    if (!queue_.empty()) return false;
    cancel_.reset();
    return true;
}

bool ClientInbox::start_completion() {
    std::lock_guard lock(mutex_);
    if (!queue_.empty()) return false;
    cancel_.reset();
    any_cancels_ = true;
    return true;
}

void ClientInbox::end_completion() {
    std::lock_guard lock(mutex_);
    any_cancels_ = false;
}

}  // namespace vs::server
