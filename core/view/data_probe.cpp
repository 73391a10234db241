// Nearest-voxel probing through the physical space (core/README.md, Coordinates).
#include "data_probe.h"

#include <cmath>

namespace vs {

ProbeSample probe_voxel(const Volume& volume, glm::dvec3 world) {
    volume.require_voxels("the data probe");
    ProbeSample s;
    s.world = world;
    const VolumePart* part = volume.part() ? &*volume.part() : nullptr;
    const PhysicalSpace& space = part ? part->whole_space : volume.physical_space();
    const glm::dvec3 index = space.grid_from_world(world) / volume.spacing();
    const glm::ivec3 n = part ? part->whole_dims : volume.dims();
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(index[a])) return s;
        const double r = std::round(index[a]);
        if (r < 0.0 || r > n[a] - 1) return s;
        s.voxel[a] = int(r);
    }
    s.inside = true;
    if (part && !part->owns(glm::dvec3(s.voxel))) return s;  // another part's voxel: value 0
    const glm::ivec3 local = part ? s.voxel - part->held.lo : s.voxel;
    s.value = volume.at(local.x, local.y, local.z);
    return s;
}

}  // namespace vs
