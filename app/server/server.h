// The accept loop: one client at a time; a second connection is told the server is busy.
#pragma once

#include <atomic>

#include "render_backend.h"
#include "session.h"

namespace vs::server {

inline constexpr const char* kBusyMessage = "the server is busy with another client";

// Accepts clients on `listen_fd` until `stop` is set (checked a few times a second), serving
// each on a thread of its own so that the loop can refuse others meanwhile. The backend, and
// with it the volume and the caches, serves every client in turn. On stop, the client in
// session is disconnected (its render cancelled) and waited for.
void serve(int listen_fd, RenderBackend& backend, const OpenedScene& opened, const SessionRules& rules,
           const Log& log, const std::atomic<bool>& stop);

}  // namespace vs::server
