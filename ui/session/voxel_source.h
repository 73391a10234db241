// Where the explorer's questions about voxels are answered: the volume in this process (at
// once, as the explorer always did) or a render server holding it (ui/remote: a frame or more
// later). Callers ask again each frame until the answer comes; a local source answers the
// first time, so the local explorer behaves exactly as before.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/labels/label_look.h"
#include "core/scene/scene.h"
#include "core/seeds/focus_maps.h"
#include "core/view/data_probe.h"
#include "core/view/slice.h"
#include "core/volume/volume.h"

namespace vs::ui {

// The render view's last hover probe: what it was asked for and what it found.
struct ProbeCache {
    glm::dvec2 at{-1e9};
    std::uint64_t version = ~std::uint64_t(0), volume = 0;
    std::optional<ProbeSample> sample;
};

struct SliceAnswer {
    SliceImage image;
    bool exact = true;  // false: the newest slice that came, for an earlier plane or size
};

class VoxelSource {
public:
    virtual ~VoxelSource() = default;
    // The slice of `plane` at w x h pixels; nullopt while nothing new has come.
    virtual std::optional<SliceAnswer> slice(const Volume& volume, const SlicePlane& plane, int w, int h) = 0;
    // The data probe at `world`: remote, the newest answer (perhaps for a point the cursor has
    // just left); nullopt before the first.
    virtual std::optional<ProbeSample> probe(const Volume& volume, glm::dvec3 world) = 0;
    // The displayed surface under image point `at` of `scene` (publication `scene_version`):
    // the outer nullopt while the answer is on its way, the inner one when nothing is visible.
    // Throws what pick_displayed_surface throws (an invalid scene).
    virtual std::optional<std::optional<glm::dvec3>> pick_displayed(const Scene& scene, const VolumePtr& volume,
                                                                     std::uint64_t scene_version, glm::dvec2 at) = 0;
    // The probe at the first visible surface under image point `at` (pick_surface) of `scene`
    // (publication `scene_version`), asked again only when the point, the version or the volume
    // changes (`cache` keeps the last answer): the inner nullopt when nothing visible is there
    // (or the scene is invalid mid-edit), the outer while a server's answer is on its way.
    virtual std::optional<std::optional<ProbeSample>> surface_probe(ProbeCache& cache, const Scene& scene,
                                                                     const VolumePtr& volume, glm::dvec2 at,
                                                                     std::uint64_t scene_version) = 0;
    // A seed's focus maps (seed_focus_maps); remote: nullopt now, the answer later.
    virtual std::optional<FocusMaps> focus_maps(const Volume& volume, glm::dvec3 position, double radius,
                                                int seed_index) = 0;
    // The label map the render draws, so that picks pass through hidden labels as the render
    // does (a server draws its own: remote sources ignore it).
    virtual void draw_labels(std::shared_ptr<const LabelLayer> /*labels*/) {}
};

// The volume in this process.
class LocalVoxels : public VoxelSource {
public:
    std::optional<SliceAnswer> slice(const Volume& volume, const SlicePlane& plane, int w, int h) override;
    std::optional<ProbeSample> probe(const Volume& volume, glm::dvec3 world) override;
    std::optional<std::optional<glm::dvec3>> pick_displayed(const Scene& scene, const VolumePtr& volume,
                                                             std::uint64_t scene_version, glm::dvec2 at) override;
    std::optional<std::optional<ProbeSample>> surface_probe(ProbeCache& cache, const Scene& scene, const VolumePtr& volume,
                                                             glm::dvec2 at, std::uint64_t scene_version) override;
    std::optional<FocusMaps> focus_maps(const Volume& volume, glm::dvec3 position, double radius,
                                        int seed_index) override;
    void draw_labels(std::shared_ptr<const LabelLayer> labels) override { labels_ = std::move(labels); }

private:
    std::shared_ptr<const LabelLayer> labels_;
};

}  // namespace vs::ui
