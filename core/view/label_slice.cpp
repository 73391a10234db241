// Nearest-voxel label lookups on the slicer's plane and at a probed point.
#include "core/view/label_slice.h"

#include "core/util/parallel_for.h"
#include "core/view/data_probe.h"

namespace vs {

std::optional<std::uint16_t> label_at(const Volume& scan, const LabelVolume& map, glm::dvec3 world) {
    if (map.dims() != scan.dims()) return std::nullopt;  // not on this scan's grid (a stale map)
    const ProbeSample probe = probe_voxel(scan, world);
    if (!probe.inside) return std::nullopt;
    return map.at(scan.index(probe.voxel.x, probe.voxel.y, probe.voxel.z));
}

std::vector<std::uint16_t> sample_label_slice(const Volume& scan, const LabelVolume& map, const SlicePlane& plane,
                                              int w, int h) {
    std::vector<std::uint16_t> labels(std::size_t(std::max(w, 0)) * std::size_t(std::max(h, 0)), 0);
    parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x)
            labels[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
                label_at(scan, map, slice_point(plane, x + 0.5, y + 0.5, w, h)).value_or(0);
    });
    return labels;
}

}  // namespace vs
