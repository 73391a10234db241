// Accepting connections: the one client in session, everyone else refused with a message.
#include "server.h"

#include <cerrno>
#include <cstring>
#include <mutex>
#include <thread>

#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include "ui/remote/frame_io.h"

namespace vs::server {

namespace {

// A client that stops reading must not hold the server for ever: a send that makes no
// progress for this long ends the session.
void limit_send_stalls(int fd) {
    timeval t{30, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
}

// The socket of the client in session, closed by the session's thread when it ends, shut down
// by the accept loop when the server stops; the lock keeps the two from crossing (a shutdown
// of a number already closed and reused).
class SessionSocket {
public:
    void open(int fd) {
        std::lock_guard lock(mutex_);
        fd_ = fd;
    }
    void close() {
        std::lock_guard lock(mutex_);
        ::close(fd_);
        fd_ = -1;
    }
    bool in_use() {
        std::lock_guard lock(mutex_);
        return fd_ >= 0;
    }
    void disconnect() {
        std::lock_guard lock(mutex_);
        if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
    }

private:
    std::mutex mutex_;
    int fd_ = -1;
};

}  // namespace

void serve(int listen_fd, RenderBackend& backend, const OpenedScene& opened, const SessionRules& rules,
           const Log& log, const std::atomic<bool>& stop) {
    std::thread session;
    SessionSocket client;
    while (!stop.load()) {
        pollfd p{listen_fd, POLLIN, 0};
        if (::poll(&p, 1, 200) <= 0) continue;
        const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
        if (fd < 0) {
            if (errno != EINTR && errno != ECONNABORTED) log(std::string("accept failed: ") + std::strerror(errno));
            continue;
        }
        limit_send_stalls(fd);
        send_without_delay(fd);
        if (client.in_use()) {
            log("second client refused: busy");
            refuse(fd, kBusyMessage);
            ::close(fd);
            continue;
        }
        if (session.joinable()) session.join();
        client.open(fd);
        session = std::thread([&, fd] {
            serve_client(fd, backend, opened, rules, log);
            client.close();
        });
    }
    client.disconnect();
    if (session.joinable()) session.join();
}

}  // namespace vs::server
