// What the server renders with: this process (InProcessBackend) or, under mpirun, every rank
// rendering its part with rank 0 serving the client (MpiBackend).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "core/render/render_types.h"
#include "core/scene/scene.h"
#include "core/util/cancel.h"
#include "core/volume/volume.h"
#include "ui/remote/query_messages.h"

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

// What an idle-time completion of the sample cache did (summed over the ranks of a
// data-parallel backend; `ms` the slowest rank's).
struct IdleCompletion {
    bool completed = false;  // every chunk of every cached ray is now sampled (on every rank)
    double ms = 0.0;
    std::uint64_t samples = 0;
    std::uint64_t cache_bytes = 0;  // the cache's size after it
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
    // Completes the sample cache the last render of `scene` left lazy (complete_sample_cache,
    // core/README.md, Completed while idle), called while the client asks nothing; returns at
    // once, the cache consistent, when `cancel` fires. Not completed when the caches hold no
    // complete sample cache for `scene`.
    virtual IdleCompletion complete_cache(const Scene& scene, const CancelToken& cancel) = 0;

    // What a client without the voxels asks of them (protocol 2; ui/remote/query_messages.h).
    // Each is quick next to a render. Throw std::exception (the client gets its what()).
    // The slicer's oblique slice (sample_slice).
    virtual SliceImage slice(const SliceRequest& request) = 0;
    // The data probe at a world point (probe_voxel).
    virtual ProbeSample probe(glm::dvec3 world) = 0;
    // The surface under an image point of `scene`, the session's current scene (picking.h).
    virtual std::optional<glm::dvec3> pick(const Scene& scene, const PickRequest& request) = 0;
    // A new seed's focus maps (seed_focus_maps).
    virtual FocusMaps focus_maps(const FocusRequest& request) = 0;
    // The information pane's facts, the units decided under `units` (the scene's volume.units).
    virtual VolumeDescription describe(UnitsSetting units) = 0;
    // True when the session may call slice, probe, pick and describe from inside render's
    // on_level (so the slicer is answered while a long render runs); a backend whose queries
    // need every rank while a render holds them says false, and they wait for the render's end.
    virtual bool answers_between_levels() const { return true; }
};

}  // namespace vs::server
