// The explorer's UI tests over a connection: a vseeds-server on the small phantom scene with the
// explorer's layout connected to it, and a connected picture against a local open of its scene.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "server_process.h"
#include "ui_test_helpers.h"

namespace vs::testing {

struct ConnectedLayout {
    std::unique_ptr<server_test::ServerProcess> server;  // on the small phantom scene, no seed
    std::string address;                                  // "127.0.0.1:PORT"
    ExplorerRun layout;  // the explorer connected to it, settled: its state gives the rectangles
};

// Writes DIR/small.vseeds.json (write_small_scene without a seed), serves it on a free port
// and runs the explorer connected to it once (DIR/layout.png).
ConnectedLayout connect_to_small_scene(const std::string& dir);

// Opens `state`'s scene locally (DIR/local_NAME.vseeds.json, DIR/local_NAME.png) and compares
// its render view with the connected screenshot `screenshot`, the first seed's outline apart.
RegionDiff against_local_open(const std::string& dir, const std::string& name, const nlohmann::json& state,
                              const std::string& screenshot);

}  // namespace vs::testing
