// What the server renders with: this process (InProcessBackend) or, under mpirun, every rank
// rendering its part with rank 0 serving the client (MpiBackend).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "core/render/render_types.h"
#include "core/scene/scene.h"
#include "core/util/cancel.h"
#include "core/volume/volume.h"

namespace vs::server {

// What the protocol tells a client about the loaded volume: a data-parallel backend reduces
// these over its ranks (each holds only its box), so the server never needs the voxels.
struct VolumeSummary {
    std::string name;
    glm::ivec3 dims{0};
    glm::dvec3 spacing{1.0};
    ValueRange range;
    std::vector<std::uint64_t> histogram;  // equal bins over `range`
};

class RenderBackend {
public:
    virtual ~RenderBackend() = default;
    // The volume every scene renders (its settings must equal `scene.volume` of the scene the
    // server opened with: the server keeps one volume).
    virtual const VolumeSummary& volume() const = 0;
    // Renders `scene` on the backend's caches, kept from one render (and one client) to the
    // next, calling `on_level` for each progressive level with the whole image so far. Throws
    // RenderCancelled when `cancel` fires, SceneError for a scene the renderer refuses.
    virtual RenderResult render(const Scene& scene, const CancelToken& cancel, const LevelCallback& on_level) = 0;
    // What the backend adds to the stats of its last render (a data-parallel one: its ranks).
    virtual void add_render_stats(nlohmann::json& /*stats*/) const {}
};

}  // namespace vs::server
