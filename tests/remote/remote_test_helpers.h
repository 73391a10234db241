// What the remote worker's tests share: requests made from scene JSON (with the local volume
// for the local worker), running requests through a worker into a texture as the explorer
// uploads it, and waiting with a deadline for what a network thread posts.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/image.h"
#include "server_process.h"
#include "server_test_helpers.h"
#include "ui/remote/remote_worker.h"
#include "ui/session/worker.h"

namespace vs::remote_test {

// The server tests' scene, edits and subprocess serve these tests too.
using server_test::edited;
using server_test::ServerProcess;
using server_test::start_test_server;
using server_test::test_scene;
using server_test::write_scene_file;

// The scene `json` describes as the explorer would publish it, with `volume` (null for remote).
ui::RenderRequest request_from(const nlohmann::json& scene, std::uint64_t version, VolumePtr volume = nullptr);

// Submits each request in turn, each after the one before went idle, uploading every update
// into a texture; returns the texture and the finished updates.
struct WorkerRun {
    Image texture;
    std::vector<ui::RenderUpdate> finished;
};
WorkerRun run_requests(ui::Worker& worker, const std::vector<ui::RenderRequest>& requests);

// Polls `ready` every few milliseconds for up to `deadline`.
bool wait_until(const std::function<bool()>& ready, std::chrono::seconds deadline = std::chrono::seconds(30));

// The answer to question `id`, waiting up to 30 s (nullopt past it).
std::optional<ui::RemoteAnswer> wait_for_answer(ui::RemoteWorker& worker, std::uint64_t id);

}  // namespace vs::remote_test
