// Rendering in the server's own process, on caches that outlive clients.
#include "in_process_backend.h"

namespace vs::server {

VolumeSummary summarise(const Volume& v) { return {v.name(), v.dims(), v.spacing(), v.range(), v.histogram()}; }

InProcessBackend::InProcessBackend(VolumePtr volume) : volume_(std::move(volume)), summary_(summarise(*volume_)) {}

RenderResult InProcessBackend::render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) {
    return vs::render(scene, volume_, caches_, cancel, on_level);
}

}  // namespace vs::server
