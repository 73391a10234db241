// Central-difference and Sobel gradients in world units, one-sided at the borders.
#include "gradient_volume.h"

#include <algorithm>

#include "core/parallel_for.h"

namespace vs {

GradientVolume::GradientVolume(const Volume& v, GradientMethod method)
    : dims_(v.dims()), cells_(v.voxel_count()) {
    max_index_ = glm::vec3(dims_ - 1);
    last_cell_ = glm::max(dims_ - 2, glm::ivec3(0));
    step_ = glm::ivec3(dims_.x > 1 ? 1 : 0, dims_.y > 1 ? dims_.x : 0,
                       dims_.z > 1 ? dims_.x * dims_.y : 0);
    const glm::dvec3 sp = v.spacing();
    const glm::ivec3 n = dims_;
    auto at = [&](int i, int j, int k) {
        return double(v.at(std::clamp(i, 0, n.x - 1), std::clamp(j, 0, n.y - 1),
                           std::clamp(k, 0, n.z - 1)));
    };
    // The distance between the two samples a difference spans: 2 inside, 1 at a border
    // (one-sided), and no derivative at all along a single-voxel axis.
    auto span = [&](int i, int count) {
        return double(std::min(i + 1, count - 1) - std::max(i - 1, 0));
    };
    // d/daxis at (i,j,k) with the smoothing weights w(-1), w(0), w(+1) across the other two axes.
    auto derivative = [&](int i, int j, int k, int axis, bool sobel) {
        glm::ivec3 p(i, j, k), e(0);
        e[axis] = 1;
        const double h = span(p[axis], n[axis]);
        if (h == 0.0) return 0.0;
        glm::ivec3 u(0), w(0);
        u[(axis + 1) % 3] = 1;
        w[(axis + 2) % 3] = 1;
        double sum = 0.0, weight = 0.0;
        for (int a = -1; a <= 1; ++a) {
            for (int b = -1; b <= 1; ++b) {
                if (!sobel && (a != 0 || b != 0)) continue;
                const double wt = (a == 0 ? 2.0 : 1.0) * (b == 0 ? 2.0 : 1.0);
                const glm::ivec3 q = p + u * a + w * b;
                const glm::ivec3 hi = glm::min(q + e, n - 1), lo = glm::max(q - e, glm::ivec3(0));
                sum += wt * (at(hi.x, hi.y, hi.z) - at(lo.x, lo.y, lo.z));
                weight += wt;
            }
        }
        return sum / weight / (h * sp[axis]);
    };
    const bool sobel = method == GradientMethod::sobel;
    // Interior voxels with central differences need none of the general border handling.
    const glm::dvec3 inv2h = 0.5 / sp;
    const std::size_t sx = 1, sy = std::size_t(n.x), sz = std::size_t(n.x) * n.y;
    const float* data = v.values().data();
    parallel_for(0, n.z, [&](int k) {
        if (!sobel && k > 0 && k + 1 < n.z && n.x > 2 && n.y > 2) {
            for (int j = 0; j < n.y; ++j) {
                for (int i = 0; i < n.x; ++i) {
                    if (j == 0 || j + 1 == n.y || i == 0 || i + 1 == n.x) {
                        cells_[index(i, j, k)] = glm::vec4(v.at(i, j, k), derivative(i, j, k, 0, false),
                                                           derivative(i, j, k, 1, false), derivative(i, j, k, 2, false));
                        continue;
                    }
                    const std::size_t c = index(i, j, k);
                    cells_[c] = glm::vec4(data[c], float((data[c + sx] - data[c - sx]) * inv2h.x),
                                          float((data[c + sy] - data[c - sy]) * inv2h.y),
                                          float((data[c + sz] - data[c - sz]) * inv2h.z));
                }
            }
            return;
        }
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i)
                cells_[index(i, j, k)] =
                    glm::vec4(v.at(i, j, k), derivative(i, j, k, 0, sobel),
                              derivative(i, j, k, 1, sobel), derivative(i, j, k, 2, sobel));
    });
}

}  // namespace vs
