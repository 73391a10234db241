// label_statistics: per-slab running sums for the labels present, merged in slab order.
#include "core/labels/label_statistics.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/util/parallel_for.h"

namespace vs {

namespace {

struct Running {
    std::uint64_t voxels = 0;
    double sum = 0.0;
    float min = std::numeric_limits<float>::infinity();
    float max = -std::numeric_limits<float>::infinity();

    void add(const Running& o) {
        voxels += o.voxels;
        sum += o.sum;
        min = std::min(min, o.min);
        max = std::max(max, o.max);
    }
};

// At most 64 slabs, and fewer when many labels would make their running sums large (about 2M
// entries, 48 MB, in all).
int slab_count(int nz, std::size_t labels) {
    const std::size_t by_memory = std::max<std::size_t>(1, (std::size_t(1) << 21) / std::max<std::size_t>(1, labels));
    return int(std::min<std::size_t>({std::size_t(nz), 64, by_memory}));
}

}  // namespace

std::vector<LabelStatistics> label_statistics(const LabelVolume& map, const Volume& scan) {
    if (map.dims() != scan.dims()) throw std::invalid_argument("label_statistics: the label map is not on the scan's grid");
    const std::vector<std::uint16_t>& present = map.present();
    // Label value -> its place in `present`, plus one; 0 for the background.
    std::vector<std::uint32_t> slot(std::size_t(map.max_label()) + 1, 0);
    for (std::size_t n = 0; n < present.size(); ++n) slot[present[n]] = std::uint32_t(n + 1);

    const int slabs = slab_count(scan.nz(), present.size());
    std::vector<std::vector<Running>> running(std::size_t(slabs), std::vector<Running>(present.size() + 1));
    const std::size_t slice = std::size_t(scan.nx()) * std::size_t(scan.ny());
    map.visit([&](const auto* labels) {
        scan.voxels().visit([&](const auto* values) {
            parallel_for(0, slabs, [&](int s) {
                std::vector<Running>& mine = running[std::size_t(s)];
                const std::size_t begin = std::size_t(scan.nz()) * std::size_t(s) / std::size_t(slabs) * slice;
                const std::size_t end = std::size_t(scan.nz()) * std::size_t(s + 1) / std::size_t(slabs) * slice;
                for (std::size_t n = begin; n < end; ++n) {
                    Running& r = mine[slot[labels[n]]];
                    const float v = float(values[n]);
                    ++r.voxels;
                    r.sum += double(v);
                    r.min = std::min(r.min, v);
                    r.max = std::max(r.max, v);
                }
            });
        });
    });
    for (int s = 1; s < slabs; ++s)
        for (std::size_t n = 0; n < running[0].size(); ++n) running[0][n].add(running[std::size_t(s)][n]);

    const glm::dvec3 spacing = scan.spacing();
    const double voxel_mm3 = spacing.x * spacing.y * spacing.z;
    std::vector<LabelStatistics> out;
    for (std::size_t n = 0; n < present.size(); ++n) {
        const Running& r = running[0][n + 1];
        out.push_back({present[n], r.voxels, double(r.voxels) * voxel_mm3, r.sum / double(r.voxels), double(r.min),
                       double(r.max)});
    }
    return out;
}

}  // namespace vs
