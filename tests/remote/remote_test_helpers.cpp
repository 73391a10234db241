// Requests, runs through a worker, and deadlines for the remote worker's tests.
#include "remote_test_helpers.h"

#include <thread>

#include "core/scene_file/scene_json.h"
#include "worker_test_helpers.h"

namespace vs::remote_test {

ui::RenderRequest request_from(const nlohmann::json& scene, std::uint64_t version, VolumePtr volume) {
    ui::RenderRequest r;
    r.scene = std::make_shared<const Scene>(scene_from_json(scene));
    r.volume = std::move(volume);
    r.version = version;
    return r;
}

WorkerRun run_requests(ui::Worker& worker, const std::vector<ui::RenderRequest>& requests) {
    WorkerRun run;
    for (const ui::RenderRequest& r : requests) {
        worker.submit(r);
        // idle() may still say yes before the network thread has taken the request: wait for
        // the request's own end.
        bool done = false;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!done && std::chrono::steady_clock::now() < deadline) {
            if (auto u = worker.take()) {
                testing::apply(run.texture, *u);
                if (u->finished && u->version == r.version) {
                    done = true;
                    run.finished.push_back(*u);
                }
            } else {
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
        }
    }
    return run;
}

bool wait_until(const std::function<bool()>& ready, std::chrono::seconds deadline) {
    const auto end = std::chrono::steady_clock::now() + deadline;
    while (std::chrono::steady_clock::now() < end) {
        if (ready()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return ready();
}

std::optional<ui::RemoteAnswer> wait_for_answer(ui::RemoteWorker& worker, std::uint64_t id) {
    std::optional<ui::RemoteAnswer> found;
    wait_until([&] {
        for (ui::RemoteAnswer& a : worker.take_answers())
            if (a.id == id) found = std::move(a);
        return found.has_value();
    });
    return found;
}

}  // namespace vs::remote_test
