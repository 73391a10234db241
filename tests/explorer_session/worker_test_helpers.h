// Ordering the render worker's thread against the test's: a gate one thread opens and another
// waits at, tiny scenes, and draining the worker's mailbox the way the UI polls it.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

#include "core/scene/scene.h"
#include "ui/session/render_worker.h"

namespace vs::testing {

// Opens once; waiting past the deadline returns false, so a broken worker fails, not hangs.
class Gate {
public:
    void open();
    bool wait(std::chrono::seconds deadline = std::chrono::seconds(20));

private:
    std::mutex mutex_;
    std::condition_variable cv_;
    bool open_ = false;
};

// A published scene and the volume it names, as the explorer hands them to the worker.
struct Published {
    std::shared_ptr<const Scene> scene;
    VolumePtr volume;
};

// The small head phantom at 32x32 pixels, progressive, seen from a direction that `variant`
// turns, with its background's red channel set to variant / 100 so a render function can
// tell requests apart.
Published tiny_scene(int variant);

// A 32x32 view of the 32-cubed sphere phantom with constant opacity, the matte on, nothing
// shown away from the seed, and one seed that `variant` puts near one of four corners: after
// the first, renders re-composite only around the seed (the overlay path), so their levels
// change part of the image.
Published tiny_seed_scene(int variant);

ui::RenderRequest request_for(const Published& published, std::uint64_t version, bool use_cache = true);

// Takes every update the worker posts until it is idle (nothing queued, running or waiting).
std::vector<ui::RenderUpdate> drain(ui::Worker& worker);

// Copies each update's dirty rectangle into `texture`, as the explorer uploads its texture.
void apply(Image& texture, const ui::RenderUpdate& update);

}  // namespace vs::testing
