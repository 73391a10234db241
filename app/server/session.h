// One client's session: hello and welcome, then scenes and edits rendered newest first, each
// progressive level sent as it finishes, until the client says bye, leaves or breaks the rules.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/scene/scene.h"
#include "ui/remote/frame_io.h"
#include "ui/remote/protocol.h"
#include "render_backend.h"
#include "served_files.h"

namespace vs::server {

// The scene the server opened with: every session starts from it, and every scene a client
// sends must name the same volume.
struct OpenedScene {
    nlohmann::json json;   // complete (scene_to_json)
    Scene scene;
    std::string base_dir;  // relative volume paths resolve against it
};

struct SessionRules {
    std::string token;        // empty: no token asked for (loopback only)
    FrameLimits limits;
    int hello_timeout_ms = 10000;  // a connection that says nothing is not a client
    const ServedFiles* files = nullptr;  // what list_files and read_scene may reach (null: nothing)
};

// How long a session waits after a final image, with nothing from the client, before it
// completes the sample cache (as the explorer's own worker waits).
inline constexpr int kIdleCompletionDelayMs = 300;

using Log = std::function<void(const std::string&)>;

// Serves the client on `fd` until it is done; the caller closes `fd` (so that, until then, it
// may shut the socket down to end the session from outside). Never throws: whatever the client
// sends, the server goes on accepting the next one.
void serve_client(int fd, RenderBackend& backend, const OpenedScene& opened, const SessionRules& rules,
                  const Log& log);

// Sends an error frame and lets the peer read it: our side shut for writing, its bytes drained
// for up to a second, so the close that the caller does next sends no reset that could discard
// the frame.
void refuse(int fd, const std::string& message);

// The volume as the welcome and volume_info frames describe it.
nlohmann::json volume_json(const VolumeSummary& volume);

}  // namespace vs::server
