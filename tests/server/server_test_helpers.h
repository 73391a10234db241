// What the server tests share: a client that retries while the server is still busy with one
// that just left, and local renders to compare the wire's images with.
#pragma once

#include <memory>

#include <nlohmann/json.hpp>

#include "ui/remote/client.h"
#include "core/render/renderer.h"

namespace vs::server_test {

// A client welcomed by the server on `port`, retrying for up to 10 s while the server says it
// is busy (a client that just left may still be leaving).
std::unique_ptr<server::Client> welcomed_client(int port, server::PixelFormat pixels = server::PixelFormat::float_rgb,
                                                const std::string& token = "");

// Renders each scene in turn on one set of caches, as the server does; returns the last image.
Image local_renders(const std::vector<nlohmann::json>& scenes);

// `scene` with the "key.path": value overrides of `set` applied (scene_json's apply_overrides).
nlohmann::json edited(nlohmann::json scene, const nlohmann::json& set);

}  // namespace vs::server_test
