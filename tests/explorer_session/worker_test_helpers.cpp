// Gates, tiny scenes and mailbox draining for the render worker's tests.
#include "worker_test_helpers.h"

#include <thread>

#include <glm/geometric.hpp>

#include "test_support.h"

namespace vs::testing {

void Gate::open() {
    {
        std::lock_guard lock(mutex_);
        open_ = true;
    }
    cv_.notify_all();
}

bool Gate::wait(std::chrono::seconds deadline) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, deadline, [&] { return open_; });
}

Published tiny_scene(int variant) {
    Scene s = small_head_scene(32);
    s.render.progressive = true;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.4 + 0.1 * variant, -1.0, 0.3));
    s.image.background = glm::dvec3(variant / 100.0, 0.0, 0.0);
    return {std::make_shared<const Scene>(std::move(s)), small_head()};
}

Published tiny_seed_scene(int variant) {
    static const VolumePtr ball = make_sphere_phantom({32, 32, 32});
    Scene s = ambient_scene(32, 32);
    s.render.progressive = true;
    s.opacity_map = constant_opacity(0.05);
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
    s.matte.enabled = true;
    s.matte.mn = 0.0;  // nothing shows away from the seed, so every move changes pixels
    // Near the four corners of the view, far apart, so a move's rectangle can miss where the
    // seed was two moves before (variants 0, 1 are one side of the view, 2, 3 the other).
    const glm::dvec3 e = ball->world_extent();
    static const glm::dvec3 kPlaces[] = {{0.25, 0.5, 0.25}, {0.75, 0.5, 0.25}, {0.25, 0.5, 0.75}, {0.75, 0.5, 0.75}};
    s.matte.seeds = {{kPlaces[variant % 4] * e, 0.15 * e.x}};
    return {std::make_shared<const Scene>(std::move(s)), ball};
}

ui::RenderRequest request_for(const Published& published, std::uint64_t version, bool use_cache) {
    ui::RenderRequest r;
    r.scene = published.scene;
    r.volume = published.volume;
    r.policy.use_cache = use_cache;
    r.version = version;
    return r;
}

std::vector<ui::RenderUpdate> drain(ui::Worker& worker) {
    std::vector<ui::RenderUpdate> out;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        if (auto u = worker.take()) out.push_back(std::move(*u));
        else if (worker.idle()) break;
        else std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return out;
}

void apply(Image& texture, const ui::RenderUpdate& update) {
    if (!update.image) return;
    const Image& im = *update.image;
    if (texture.width != im.width || texture.height != im.height) {
        texture = im;  // a new size uploads the whole image
        return;
    }
    for (int y = update.dirty.y0; y < update.dirty.y1; ++y)
        for (int x = update.dirty.x0; x < update.dirty.x1; ++x) texture.at(x, y) = im.at(x, y);
}

}  // namespace vs::testing
