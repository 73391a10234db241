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
    return pick_displayed_surface(scene, volume, at.x, at.y, kPickFraction, kPickMinAlpha, labels_.get());
}

std::optional<std::optional<ProbeSample>> LocalVoxels::surface_probe(ProbeCache& cache, const Scene& scene,
                                                                     const VolumePtr& data, glm::dvec2 at,
                                                                     std::uint64_t version) {
    std::optional<ProbeSample>& last = cache.sample;
    const std::uint64_t volume = data->id();
    if (at == cache.at && version == cache.version && volume == cache.volume) return last;
    cache.at = at;
    cache.version = version;
    cache.volume = volume;
    last.reset();
    try {
        if (const auto p = pick_surface(scene, data, at.x, at.y, kPickThreshold, labels_.get())) last = probe_voxel(*data, *p);
    } catch (const std::exception&) {
        // An invalid scene mid-edit: no probe this frame; the render view says what is wrong.
    }
    return last;
}

std::optional<FocusMaps> LocalVoxels::focus_maps(const Volume& volume, glm::dvec3 position, double radius, int seed_index) {
    return seed_focus_maps(volume, position, radius, seed_index);
}

}  // namespace vs::ui
