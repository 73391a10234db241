// Where the server listens: "ADDR:PORT" parsed, checked for loopback, and bound.
#pragma once

#include <string>

namespace vs::server {

struct ListenAddress {
    std::string host = "127.0.0.1";  // an IPv4 address, or "localhost"
    int port = 7070;                 // 0: the system picks a free port
};

// Parses "ADDR:PORT" ("127.0.0.1:7070", "0.0.0.0:0", "localhost:9000"). Throws
// std::invalid_argument naming what is wrong.
ListenAddress parse_listen_address(const std::string& text);

// Whether only this machine can reach the address (127.0.0.0/8 or "localhost").
bool is_loopback(const ListenAddress& address);

// A listening TCP socket bound to `address`; `bound_port` receives the port (the one the
// system chose for port 0). Throws std::runtime_error with the system's reason.
int open_listener(const ListenAddress& address, int& bound_port);

}  // namespace vs::server
