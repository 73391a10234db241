// Connecting with POSIX sockets and speaking the protocol app/server/README.md describes.
#include "client.h"

#include <cerrno>
#include <cstring>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "core/util/elapsed.h"
#include "protocol.h"

namespace vs::server {

using nlohmann::json;

std::vector<json> RenderUpdate::images() const {
    std::vector<json> out;
    for (const json& f : frames)
        if (f["type"] == "image") out.push_back(f);
    return out;
}

Client::Client(const std::string& host, int port, int timeout_ms) : timeout_ms_(timeout_ms) {
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(std::uint16_t(port));
    if (::inet_pton(AF_INET, host == "localhost" ? "127.0.0.1" : host.c_str(), &sa.sin_addr) != 1)
        throw std::runtime_error("\"" + host + "\" is not an IPv4 address or localhost");
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("cannot open a socket: ") + std::strerror(errno));
    timeval t{timeout_ms / 1000, (timeout_ms % 1000) * 1000};
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd_);
        throw std::runtime_error("cannot connect to " + host + ":" + std::to_string(port) + ": " + why);
    }
    send_without_delay(fd_);
}

Client::~Client() {
    if (fd_ >= 0) ::close(fd_);
}

json Client::hello(const std::string& token, PixelFormat pixels) {
    json h = {{"type", "hello"}, {"protocol", kProtocolVersion}, {"pixels", to_string(pixels)}};
    if (!token.empty()) h["token"] = token;
    write_frame(fd_, h);
    Frame f;
    try {
        f = receive();
    } catch (const FrameError& e) {
        // Something else listens there (a web server, another program's port): say so, not
        // only what its first bytes looked like as a frame.
        throw std::runtime_error(std::string("the program there is not a vseeds-server: its answer to the hello is "
                                             "not the protocol's (") + e.what() + ")");
    }
    if (f.header["type"] == "error") throw ServerError(f.header.value("message", ""));
    if (f.header["type"] != "welcome") throw std::runtime_error("the server answered the hello with " + f.header.dump());
    return f.header;
}

int Client::send_scene(const json& scene) {
    write_frame(fd_, {{"type", "scene"}, {"scene", scene}});
    return ++sent_;
}

int Client::send_edit(const json& set) {
    write_frame(fd_, {{"type", "edit"}, {"set", set}});
    return ++sent_;
}

void Client::request_volume_info() { write_frame(fd_, {{"type", "volume_info"}}); }

int Client::ask(const std::string& type, json fields) {
    fields["type"] = type;
    fields["id"] = ++asked_;
    write_frame(fd_, fields);
    return asked_;
}

Frame Client::wait_for_answer(int id) {
    for (;;) {
        Frame f = receive();
        const json& h = f.header;
        if (h["type"] == "error" && !h.contains("version") && !h.contains("id")) throw ServerError(h.value("message", ""));
        if (h.value("id", json()) != json(id)) continue;
        if (h["type"] == "error") throw ServerError(h.value("message", ""));
        return f;
    }
}

void Client::bye() { write_frame(fd_, {{"type", "bye"}}); }

Frame Client::receive() {
    Frame f = read_frame(fd_, limits_, timeout_ms_);
    if (f.header["type"] == "image") {
        const auto start = SteadyClock::now();
        paint_patch(f.header, f.payload, image_);
        ReceiveTiming& t = received_[f.header.value("version", -1)];
        t.decoding_ms += ms_since(start);
        t.transfer_ms += f.transfer_ms;
        t.payload_bytes += f.payload.size();
        ++t.patches;
    }
    return f;
}

ReceiveTiming Client::take_receive_timing(int version) {
    const auto it = received_.find(version);
    const ReceiveTiming t = it == received_.end() ? ReceiveTiming{} : it->second;
    received_.erase(received_.begin(), received_.upper_bound(version));
    return t;
}

RenderUpdate Client::wait_for(int version) {
    RenderUpdate u;
    for (;;) {
        Frame f = receive();
        const json& h = f.header;
        const int v = h.value("version", -1);
        const std::string type = h["type"].get<std::string>();
        if (type == "error" && !h.contains("version")) throw ServerError(h.value("message", ""));
        if (v != version) continue;
        u.frames.push_back(h);
        if (type == "error") {
            u.error = h.value("message", "");
            return u;
        }
        if (type == "done") {
            u.done = h;
            return u;
        }
    }
}

}  // namespace vs::server
