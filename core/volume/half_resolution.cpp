// The 2x2x2 mean of a volume, one output slice per task.
#include "core/volume/half_resolution.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/util/parallel_for.h"

namespace vs {

std::shared_ptr<const Volume> half_resolution(const Volume& fine) {
    fine.require_voxels("a half-resolution copy");
    const glm::ivec3 n = fine.dims();
    if (n.x < 2 || n.y < 2 || n.z < 2) throw std::invalid_argument("half_resolution: every axis needs two voxels");
    const glm::ivec3 m = (n + 1) / 2;
    std::vector<float> out(std::size_t(m.x) * m.y * m.z);
    fine.voxels().visit([&](const auto* v) {
        auto at = [&](int i, int j, int k) { return float(v[fine.index(i, j, k)]); };
        parallel_for(0, m.z, [&](int k) {
            const int k0 = 2 * k, k1 = std::min(2 * k + 1, n.z - 1);
            for (int j = 0; j < m.y; ++j) {
                const int j0 = 2 * j, j1 = std::min(2 * j + 1, n.y - 1);
                float* row = out.data() + (std::size_t(k) * m.y + j) * m.x;
                for (int i = 0; i < m.x; ++i) {
                    const int i0 = 2 * i, i1 = std::min(2 * i + 1, n.x - 1);
                    const float sum = at(i0, j0, k0) + at(i1, j0, k0) + at(i0, j1, k0) + at(i1, j1, k0) +
                                      at(i0, j0, k1) + at(i1, j0, k1) + at(i0, j1, k1) + at(i1, j1, k1);
                    row[i] = 0.125f * sum;
                }
            }
        });
    });
    return std::make_shared<const Volume>(m.x, m.y, m.z, 2.0 * fine.spacing(), std::move(out), ScalarType::f32,
                                          fine.name() + " (half resolution)");
}

}  // namespace vs
