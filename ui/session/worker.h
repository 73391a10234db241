// What the explorer renders through: a worker that takes the newest request, hands progressive
// levels back through a mailbox the UI polls once a frame, and never makes the UI wait. The
// local RenderWorker renders in this process; the RemoteWorker (ui/remote) asks vseeds-server.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/render/render_types.h"
#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs::ui {

// What to render: the user's scene as it was published, how to render it, and which
// publication it is (versions only grow; a newer one makes every older one stale).
struct RenderRequest {
    std::shared_ptr<const Scene> scene;
    VolumePtr volume;  // the volume scene->volume names (null for a remote worker: the server holds it)
    RenderPolicy policy;
    std::uint64_t version = 0;
};

// What the worker has produced since the UI last looked: the image so far (a private copy)
// and the union of every rectangle that changed, so a missed level is never lost.
struct RenderUpdate {
    std::uint64_t version = 0;
    std::shared_ptr<const Image> image;  // null when only an error is reported
    Rect dirty;
    int stride = 1;
    bool finished = false;
    RenderStats stats;   // valid when finished
    std::string error;   // the scene could not be rendered
};

// The last idle-time completion of the cache that ran to its end.
struct CompletionReport {
    std::uint64_t version = 0;  // the request whose cache it completed
    std::uint64_t samples = 0;
    double ms = 0.0;
    std::size_t cache_bytes = 0;  // the cache's size after it
};

// The last finished remote render, stage by stage (ui/remote/README.md, Timing): the server's
// figures from its done stats, this side's measured by the worker. All zero for a local worker.
struct LinkStages {
    double server_ms = 0.0;       // the server's whole time for it, from taking it up to its done
    double handout_ms = 0.0;      // the scene handed to the ranks (a data-parallel server)
    double render_ms = 0.0;       // the ranks' rendering, as rank 0 waited for the slowest
    double compositing_ms = 0.0;  // direct send and gather (0 for a one-process server)
    double encoding_ms = 0.0;     // the server's packing (srgb8, f32) and zlib
    double sending_ms = 0.0;      // the server's socket writes
    double transfer_ms = 0.0;     // each image frame's first byte to its last, here, summed
    double decoding_ms = 0.0;     // zlib and unpacking into the worker's picture
    double painting_ms = 0.0;     // the picture copied into the updates the UI takes
    std::uint64_t payload_bytes = 0;  // the image frames' payloads received
    int patches = 0;
    int ranks = 1;
    std::vector<std::uint64_t> peak_rss_bytes;  // the server's, per rank (one for a one-process server)
};

// Where the pictures come from, for the status line: a local worker is always "connected".
struct WorkerLink {
    bool remote = false;
    bool connected = true;
    std::string server;         // host:port of a remote worker
    std::string problem;        // why the connection was lost or refused (empty while it is fine)
    double round_trip_ms = 0.0; // the last request's submit to its done, as the UI saw it
    double server_ms = 0.0;     // what the server spent rendering it
    LinkStages stages;          // the same render, stage by stage
};

// Posts `update` into a worker's one-slot mailbox, keeping what the UI has not taken yet: the
// dirty rectangles unite (a new size replaces the texture whole), and an error report keeps
// the pixels before it. The caller holds the mailbox's lock.
void post_to_mailbox(std::optional<RenderUpdate>& mailbox, RenderUpdate update);
// Empties the mailbox into what it returns (the caller holds its lock).
inline std::optional<RenderUpdate> take_from_mailbox(std::optional<RenderUpdate>& mailbox) {
    std::optional<RenderUpdate> out;
    out.swap(mailbox);
    return out;
}

class Worker {
public:
    virtual ~Worker() = default;
    // Queues a request, replacing any queued one, and cancels an older render in flight.
    virtual void submit(RenderRequest request) = 0;
    // What came since the last take; never blocks on a render or the network.
    virtual std::optional<RenderUpdate> take() = 0;
    // Nothing queued, nothing rendering, nothing waiting in the mailbox.
    virtual bool idle() const = 0;
    // True while a render is queued or in flight.
    virtual bool busy() const = 0;
    // The last idle-time completion of the cache that ran to its end.
    virtual std::optional<CompletionReport> last_completion() const = 0;
    virtual WorkerLink link() const { return {}; }
    // Asks a lost connection to be made again (the last request is re-sent); local: nothing.
    virtual void reconnect() {}
};

}  // namespace vs::ui
