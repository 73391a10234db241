// Reading and writing frames with POSIX sockets: whole reads and writes, deadlines by poll().
#include "frame_io.h"

#include <cerrno>
#include <chrono>
#include <cstring>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>

#include "core/util/elapsed.h"
#include "core/util/json_depth.h"

namespace vs::server {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// Reads exactly `n` bytes; `deadline` unset waits for ever. `first_byte`, when given and unset,
// gets the time the first of them arrived.
void read_exact(int fd, std::uint8_t* out, std::size_t n, const std::optional<Clock::time_point>& deadline,
                std::optional<Clock::time_point>* first_byte = nullptr) {
    while (n > 0) {
        if (deadline) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
            if (left <= 0) throw FrameTimeout("no whole frame arrived in time");
            pollfd p{fd, POLLIN, 0};
            const int ready = ::poll(&p, 1, int(left));
            if (ready < 0 && errno == EINTR) continue;
            if (ready == 0) throw FrameTimeout("no whole frame arrived in time");
        }
        const ssize_t got = ::recv(fd, out, n, 0);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) throw ConnectionClosed(got == 0 ? "the peer closed the connection" : std::strerror(errno));
        if (first_byte && !*first_byte) *first_byte = Clock::now();
        out += got;
        n -= std::size_t(got);
    }
}

void write_all(int fd, const std::uint8_t* data, std::size_t n) {
    while (n > 0) {
        const ssize_t put = ::send(fd, data, n, MSG_NOSIGNAL);
        if (put < 0 && errno == EINTR) continue;
        if (put <= 0) throw ConnectionClosed(std::string("cannot send: ") + std::strerror(errno));
        data += put;
        n -= std::size_t(put);
    }
}

}  // namespace

Frame read_frame(int fd, const FrameLimits& limits, int timeout_ms) {
    std::optional<Clock::time_point> deadline;
    if (timeout_ms >= 0) deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    std::uint8_t prefix[4];
    std::optional<Clock::time_point> first_byte;
    read_exact(fd, prefix, 4, deadline, &first_byte);
    const std::uint32_t length = std::uint32_t(prefix[0]) | std::uint32_t(prefix[1]) << 8 |
                                 std::uint32_t(prefix[2]) << 16 | std::uint32_t(prefix[3]) << 24;
    if (length == 0) throw FrameError("a frame's header is empty");
    if (length > limits.max_header_bytes)
        throw FrameError("a frame's header of " + std::to_string(length) + " bytes is over the limit of " +
                         std::to_string(limits.max_header_bytes));
    std::string text(length, '\0');
    read_exact(fd, reinterpret_cast<std::uint8_t*>(text.data()), length, deadline);
    Frame frame;
    // The same bounds as every JSON input (nesting depth, repeated keys): core/util/json_depth.h.
    JsonFile parsed = parse_json_text(text);
    if (!parsed.value) throw FrameError("a frame's header " + parsed.problem);
    frame.header = std::move(*parsed.value);
    if (!frame.header.is_object()) throw FrameError("a frame's header must be a JSON object");
    if (!frame.header.contains("type") || !frame.header["type"].is_string())
        throw FrameError("a frame's header has no string \"type\"");
    if (frame.header.contains("payload_bytes")) {
        const json& n = frame.header["payload_bytes"];
        if (!n.is_number_unsigned() || n.get<std::uint64_t>() > limits.max_payload_bytes)
            throw FrameError("a frame's \"payload_bytes\" must be a count of at most " +
                             std::to_string(limits.max_payload_bytes));
        frame.payload.resize(n.get<std::size_t>());
        read_exact(fd, frame.payload.data(), frame.payload.size(), deadline);
    }
    frame.transfer_ms = ms_since(*first_byte);
    return frame;
}

void send_without_delay(int fd) {
    const int on = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
}

void write_frame(int fd, json header, const std::vector<std::uint8_t>& payload) {
    if (!payload.empty()) header["payload_bytes"] = payload.size();
    // A message may quote a client's or a file's bytes: ones that are not UTF-8 are replaced
    // rather than failing the frame.
    const std::string text = header.dump(-1, ' ', false, json::error_handler_t::replace);
    const auto n = std::uint32_t(text.size());
    std::vector<std::uint8_t> bytes(4 + text.size());
    bytes[0] = std::uint8_t(n);
    bytes[1] = std::uint8_t(n >> 8);
    bytes[2] = std::uint8_t(n >> 16);
    bytes[3] = std::uint8_t(n >> 24);
    std::memcpy(bytes.data() + 4, text.data(), text.size());
    // One send for the header and, separately, the payload: the header alone is small.
    write_all(fd, bytes.data(), bytes.size());
    if (!payload.empty()) write_all(fd, payload.data(), payload.size());
}

}  // namespace vs::server
