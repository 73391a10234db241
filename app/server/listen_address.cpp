// Parsing the --listen address and opening the listening socket (POSIX, IPv4).
#include "listen_address.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace vs::server {

namespace {

in_addr ipv4_of(const ListenAddress& a) {
    in_addr addr{};
    const std::string host = a.host == "localhost" ? "127.0.0.1" : a.host;
    if (::inet_pton(AF_INET, host.c_str(), &addr) != 1)
        throw std::invalid_argument("listen address \"" + a.host + "\" is not an IPv4 address or localhost");
    return addr;
}

}  // namespace

ListenAddress parse_listen_address(const std::string& text) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
        throw std::invalid_argument("--listen \"" + text + "\" must look like ADDR:PORT, e.g. 127.0.0.1:7070");
    ListenAddress a;
    a.host = text.substr(0, colon);
    const std::string port = text.substr(colon + 1);
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), a.port);
    if (ec != std::errc() || end != port.data() + port.size() || a.port < 0 || a.port > 65535)
        throw std::invalid_argument("--listen \"" + text + "\": port \"" + port + "\" must be a number in 0..65535");
    ipv4_of(a);  // refuse a host we cannot bind before anything loads
    return a;
}

bool is_loopback(const ListenAddress& a) { return (ntohl(ipv4_of(a).s_addr) >> 24) == 127; }

int open_listener(const ListenAddress& a, int& bound_port) {
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(std::uint16_t(a.port));
    sa.sin_addr = ipv4_of(a);
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error(std::string("cannot open a socket: ") + std::strerror(errno));
    const int on = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);  // a restart may reuse the port at once
    if (::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0 || ::listen(fd, 4) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw std::runtime_error("cannot listen on " + a.host + ":" + std::to_string(a.port) + ": " + why);
    }
    socklen_t len = sizeof sa;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
    bound_port = ntohs(sa.sin_port);
    return fd;
}

}  // namespace vs::server
