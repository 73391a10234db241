// resample_labels: the scan index to label index map is affine, so each voxel costs three adds.
#include "core/labels/label_resample.h"

#include <cmath>
#include <type_traits>
#include <vector>

#include "core/util/parallel_for.h"

namespace vs {

namespace {

bool near(glm::dvec3 a, glm::dvec3 b) {
    const glm::dvec3 d = glm::abs(a - b);
    return d.x <= 1e-6 && d.y <= 1e-6 && d.z <= 1e-6;
}

// The label grid's (fractional) voxel index of the scan's voxel index: label = base + step * index.
struct IndexMap {
    glm::dvec3 base;
    glm::dmat3 step;  // column a: the change in label index per scan index along axis a
};

IndexMap index_map(const Volume& label_grid, const Volume& scan) {
    const auto label_index = [&](glm::dvec3 scan_index) {
        const glm::dvec3 world = scan.physical_space().world_from_grid(scan_index * scan.spacing());
        return label_grid.physical_space().grid_from_world(world) / label_grid.spacing();
    };
    IndexMap map{label_index(glm::dvec3(0.0)), glm::dmat3(0.0)};
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 unit(0.0);
        unit[a] = 1.0;
        map.step[a] = label_index(unit) - map.base;
    }
    return map;
}

}  // namespace

bool same_grid(const Volume& a, const Volume& b) {
    if (a.dims() != b.dims() || !near(a.spacing(), b.spacing())) return false;
    const PhysicalSpace &sa = a.physical_space(), &sb = b.physical_space();
    return near(sa.origin, sb.origin) && near(sa.directions[0], sb.directions[0]) &&
           near(sa.directions[1], sb.directions[1]) && near(sa.directions[2], sb.directions[2]);
}

ResampledLabels resample_labels(const VoxelStorage& labels, const Volume& label_grid, const Volume& scan,
                                const std::atomic<bool>* cancel) {
    const IndexMap map = index_map(label_grid, scan);
    const glm::dvec3 limit = glm::dvec3(label_grid.dims());
    const std::size_t lnx = std::size_t(label_grid.nx()), lny = std::size_t(label_grid.ny());
    ResampledLabels out{VoxelStorage::allocate(labels.type(), scan.voxel_count()), 0};
    std::vector<std::size_t> inside(std::size_t(scan.nz()), 0);
    const auto resample = [&](const auto* from, auto* to) {
        parallel_for(0, scan.nz(), [&](int k) {
            if (cancel && cancel->load(std::memory_order_relaxed)) return;
            std::size_t hits = 0;
            for (int j = 0; j < scan.ny(); ++j) {
                const glm::dvec3 row = map.base + map.step[2] * double(k) + map.step[1] * double(j);
                auto* out_row = to + scan.index(0, j, k);
                for (int i = 0; i < scan.nx(); ++i) {
                    // Nearest voxel: floor(x + 0.5), compared as doubles so far-away points cannot overflow an int.
                    const glm::dvec3 nearest = glm::floor(row + map.step[0] * double(i) + 0.5);
                    const bool in = nearest.x >= 0.0 && nearest.y >= 0.0 && nearest.z >= 0.0 &&
                                    nearest.x < limit.x && nearest.y < limit.y && nearest.z < limit.z;
                    out_row[i] = 0;
                    if (!in) continue;
                    out_row[i] = from[(std::size_t(nearest.z) * lny + std::size_t(nearest.y)) * lnx +
                                      std::size_t(nearest.x)];
                    ++hits;
                }
            }
            inside[std::size_t(k)] = hits;
        });
    };
    if (labels.type() == StorageType::u8) resample(labels.as<std::uint8_t>(), out.labels.mutable_as<std::uint8_t>());
    else resample(labels.as<std::uint16_t>(), out.labels.mutable_as<std::uint16_t>());
    for (const std::size_t hits : inside) out.inside += hits;
    out.cancelled = cancel && cancel->load();
    return out;
}

}  // namespace vs
