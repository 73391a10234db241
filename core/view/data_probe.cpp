// Nearest-voxel probing through the physical space (core/README.md, Coordinates).
#include "data_probe.h"

#include <cmath>

namespace vs {

ProbeSample probe_voxel(const Volume& volume, glm::dvec3 world) {
    volume.require_voxels("the data probe");
    ProbeSample s;
    s.world = world;
    const glm::dvec3 index = volume.physical_space().grid_from_world(world) / volume.spacing();
    const glm::ivec3 n = volume.dims();
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(index[a])) return s;
        const double r = std::round(index[a]);
        if (r < 0.0 || r > n[a] - 1) return s;
        s.voxel[a] = int(r);
    }
    s.inside = true;
    s.value = volume.at(s.voxel.x, s.voxel.y, s.voxel.z);
    return s;
}

}  // namespace vs
