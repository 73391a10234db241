// Length-prefixed frames over a stream socket: a 4-byte little-endian header length, a JSON
// header, then the binary payload whose size the header's "payload_bytes" states.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vs::server {

struct Frame {
    nlohmann::json header;              // always an object with a string "type"
    std::vector<std::uint8_t> payload;  // empty unless the header states "payload_bytes"
    // From the frame's first byte in this process to its last (read_frame's; 0 for frames
    // made here): what the network and the peer's writes took, the wait before it excluded.
    double transfer_ms = 0.0;
};

// A frame that breaks the protocol (oversized, not JSON, no type): the peer gets an error
// frame with this message and is closed.
class FrameError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The peer closed the connection (or it broke) where a frame was due.
class ConnectionClosed : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// No whole frame arrived within the time asked for.
class FrameTimeout : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct FrameLimits {
    std::uint32_t max_header_bytes = 64u << 20;   // a scene with large maps stays far below
    std::uint64_t max_payload_bytes = 1ull << 30;  // a 16k x 16k float image would not fit: refused
};

// Reads one frame. `timeout_ms` < 0 waits for ever (the server's reader thread, which a
// shutdown() of the socket wakes); otherwise throws FrameTimeout when the whole frame has not
// arrived in time. Throws FrameError for a frame beyond `limits` or whose header is not a JSON
// object with a string "type", ConnectionClosed at end of stream.
Frame read_frame(int fd, const FrameLimits& limits, int timeout_ms = -1);

// Sends every write at once (TCP_NODELAY) on a connected socket. Frames are written header
// then payload, and a render's frames follow one another with nothing to answer them, so
// Nagle's algorithm would hold each frame's last partial segment until the peer's delayed
// acknowledgement: about 40 ms per edit on Linux, even over the loopback address.
void send_without_delay(int fd);

// Writes one frame, setting "payload_bytes" in the header when there is a payload. Throws
// ConnectionClosed when the peer is gone. Never raises SIGPIPE.
void write_frame(int fd, nlohmann::json header, const std::vector<std::uint8_t>& payload = {});

}  // namespace vs::server
