// The local voxel source: the core's own slice, probe, pick and focus maps, computed at once.
#include "voxel_source.h"

#include "core/render/picking.h"

namespace vs::ui {

std::optional<SliceAnswer> LocalVoxels::slice(const Volume& volume, const SlicePlane& plane, int w, int h) {
    return SliceAnswer{sample_slice(volume, plane, w, h), true};
}

std::optional<ProbeSample> LocalVoxels::probe(const Volume& volume, glm::dvec3 world) { return probe_voxel(volume, world); }

std::optional<std::optional<glm::dvec3>> LocalVoxels::pick_displayed(const Scene& scene, const VolumePtr& volume,
                                                                     std::uint64_t, glm::dvec2 at) {
    return pick_displayed_surface(scene, volume, at.x, at.y);
}

std::optional<FocusMaps> LocalVoxels::focus_maps(const Volume& volume, glm::dvec3 position, double radius, int seed_index) {
    return seed_focus_maps(volume, position, radius, seed_index);
}

}  // namespace vs::ui
