// Central-difference and Sobel gradients in world units, one-sided at the borders.
#include "gradient_volume.h"

#include <algorithm>
#include <cstdint>

#include "core/util/parallel_for.h"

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

void GradientVolume::sample_lanes(const float* __restrict qx, const float* __restrict qy,
                                  const float* __restrict qz, int n, float* __restrict value,
                                  float* __restrict gx, float* __restrict gy, float* __restrict gz) const {
    alignas(64) int base[kLanes];
    alignas(64) float fx[kLanes], fy[kLanes], fz[kLanes];
    const float mx = max_index_.x, my = max_index_.y, mz = max_index_.z;
    const int lx = last_cell_.x, ly = last_cell_.y, lz = last_cell_.z;
    // Cell indices fit 32-bit lanes: a Volume has at most 2^31 voxels (Volume::kMaxVoxels).
    static_assert(Volume::kMaxVoxels <= std::int64_t(1) << 31);
    const int row = step_.y, slice = step_.z;  // 0 along single-voxel axes, where the index is 0
    // As sample(): clamped to the data box (NaN to 0), the cell's corner no further than the
    // last cell, the fractions from that corner.
    for (int j = 0; j < n; ++j) {
        float x = qx[j] > 0.0f ? qx[j] : 0.0f, y = qy[j] > 0.0f ? qy[j] : 0.0f, z = qz[j] > 0.0f ? qz[j] : 0.0f;
        x = x < mx ? x : mx;
        y = y < my ? y : my;
        z = z < mz ? z : mz;
        int i = int(x), k = int(y), l = int(z);
        i = i < lx ? i : lx;
        k = k < ly ? k : ly;
        l = l < lz ? l : lz;
        fx[j] = x - float(i);
        fy[j] = y - float(k);
        fz[j] = z - float(l);
        base[j] = l * slice + k * row + i;
    }
    const glm::vec4* cells = cells_.data();
    const std::size_t dx = step_.x, dy = step_.y, dz = step_.z;
    int j = 0;
#if defined(__SSE2__)
    auto at = [&](int p) {
        return trilinear(cells + base[p], dx, dy, dz, _mm_set1_ps(fx[p]), _mm_set1_ps(fy[p]), _mm_set1_ps(fz[p]));
    };
    j = sse::store_rows_as_columns(at, n, value, gx, gy, gz);
#endif
    for (; j < n; ++j) {
        const glm::vec4 s = sample<float>(glm::vec3(qx[j], qy[j], qz[j]));
        value[j] = s.x;
        gx[j] = s.y;
        gy[j] = s.z;
        gz[j] = s.w;
    }
}

}  // namespace vs
