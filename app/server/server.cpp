// Accepting connections: the one client in session, everyone else refused with a message.
#include "server.h"

#include <cerrno>
#include <cstring>
#include <thread>

#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>

namespace vs::server {

namespace {

// A client that stops reading must not hold the server for ever: a send that makes no
// progress for this long ends the session.
void limit_send_stalls(int fd) {
    timeval t{30, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
}

}  // namespace

void serve(int listen_fd, RenderBackend& backend, const OpenedScene& opened, const SessionRules& rules,
           const Log& log, const std::atomic<bool>& stop) {
    std::thread session;
    std::atomic<bool> in_session{false};
    while (!stop.load()) {
        pollfd p{listen_fd, POLLIN, 0};
        if (::poll(&p, 1, 200) <= 0) continue;
        const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
        if (fd < 0) {
            if (errno != EINTR && errno != ECONNABORTED) log(std::string("accept failed: ") + std::strerror(errno));
            continue;
        }
        limit_send_stalls(fd);
        if (in_session.load()) {
            log("second client refused: busy");
            refuse(fd, kBusyMessage);
            continue;
        }
        if (session.joinable()) session.join();
        in_session.store(true);
        session = std::thread([&, fd] {
            serve_client(fd, backend, opened, rules, log);
            in_session.store(false);
        });
    }
    if (session.joinable()) session.join();
}

}  // namespace vs::server
