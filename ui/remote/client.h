// The client side of vseeds-server's protocol: connect, hello, send scenes and edits, receive
// frames and keep the picture they paint. Used by the server's tests and the explorer's RemoteWorker.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/image.h"
#include "frame_io.h"
#include "image_patch.h"

namespace vs::server {

// The server answered with an error frame (its message is what()).
class ServerError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// What a render of one version brought: every frame's header in order, and its end.
struct RenderUpdate {
    std::vector<nlohmann::json> frames;  // image, cancelled and error headers, then done
    nlohmann::json done;                 // the done frame (null when the version was refused)
    std::string error;                   // the error frame's message for this version, if any
    std::vector<nlohmann::json> images() const;  // the image headers of this version
};

// What this side spent receiving one version's image frames (ui/remote/README.md, Timing).
struct ReceiveTiming {
    double transfer_ms = 0.0;  // first byte to last of each image frame, summed
    double decoding_ms = 0.0;  // zlib and unpacking into the picture (paint_patch), summed
    double painting_ms = 0.0;  // the caller's own: a RemoteWorker's copy of the picture for the UI
    std::uint64_t payload_bytes = 0;  // the image frames' payloads, as they crossed the network
    int patches = 0;
};

class Client {
public:
    // Connects to host:port (IPv4 or "localhost"). Throws std::runtime_error.
    Client(const std::string& host, int port, int timeout_ms = 10000);
    ~Client();
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;

    // Says hello; returns the welcome header (volume, scene). Throws ServerError when refused.
    nlohmann::json hello(const std::string& token = "", PixelFormat pixels = PixelFormat::float_rgb);

    // Each returns the version the server gives the message (1 for the first scene or edit).
    int send_scene(const nlohmann::json& scene);
    int send_edit(const nlohmann::json& set);
    void request_volume_info();
    // Sends a question (slice, probe, pick, volume_facts) with `fields` and a fresh id; returns
    // the id its answer (or error) carries.
    int ask(const std::string& type, nlohmann::json fields = nlohmann::json::object());
    // Receives until the answer or error of question `id` (images on the way are painted);
    // throws ServerError for an error answer.
    Frame wait_for_answer(int id);
    void bye();

    // The next frame; an image frame is painted into image() first. Throws FrameTimeout when
    // none arrives in time, ConnectionClosed when the server closed.
    Frame receive();
    // Receives until the done or the error of `version`, painting images.
    RenderUpdate wait_for(int version);

    // The image frames of `version` received so far, for the caller to add its own stages to.
    ReceiveTiming& receive_timing(int version) { return received_[version]; }
    // Those of `version`, forgotten with every older version's (a cancelled one's never come).
    ReceiveTiming take_receive_timing(int version);

    const Image& image() const { return image_; }
    int fd() const { return fd_; }
    void set_timeout(int ms) { timeout_ms_ = ms; }
    int timeout() const { return timeout_ms_; }

private:
    int fd_ = -1;
    int timeout_ms_;
    int sent_ = 0;
    int asked_ = 0;
    Image image_;
    FrameLimits limits_;
    std::map<int, ReceiveTiming> received_;  // server version -> its image frames' timing
};

}  // namespace vs::server
