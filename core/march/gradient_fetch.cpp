// The per-sample fetches that read the voxels: the on-the-fly kernel, and the exact reference fetch in double.
#include "gradient_volume.h"

#include <cstddef>
#include <type_traits>

#include "core/march/gradient_on_the_fly.h"

namespace vs {

GradientVolume::LanesKernel GradientVolume::on_the_fly_kernel(const VoxelStorage& voxels) {
    return voxels.visit([](const auto* data) -> LanesKernel {
        using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
        return &GradientVolume::on_the_fly_lanes<T>;
    });
}

// As sample(): each point clamped to the data box (NaN to 0), its cell's corner no further than
// the last cell, the fractions from that corner. Central differences on cells whose 4^3
// neighbourhood is inside take central_on_the_fly (twelve row loads with SSE4.1), those at the
// borders central_at_border; Sobel, a slower generic path, takes the exact fetch's corners in
// double.
template <class T>
void GradientVolume::on_the_fly_lanes(const GradientVolume& g, const float* __restrict qx, const float* __restrict qy,
                                      const float* __restrict qz, int n, float* __restrict value, float* __restrict gx,
                                      float* __restrict gy, float* __restrict gz) {
    const T* __restrict data = static_cast<const T*>(g.voxels_);
    const glm::ivec3 lo(1), hi = g.dims_ - 3;  // the cell origins with no border handling
    const bool central = !g.op_.sobel();
    const std::ptrdiff_t row = g.dims_.x, slice = std::ptrdiff_t(g.dims_.x) * g.dims_.y;
    alignas(64) std::ptrdiff_t base[kLanes];
    alignas(64) float fx[kLanes], fy[kLanes], fz[kLanes];
    alignas(64) glm::ivec3 corner[kLanes];
    bool inside[kLanes];
    for (int j = 0; j < n; ++j) {
        // Selects, as in sample_lanes, so NaN clamps to 0.
        glm::vec3 q(qx[j] > 0.0f ? qx[j] : 0.0f, qy[j] > 0.0f ? qy[j] : 0.0f, qz[j] > 0.0f ? qz[j] : 0.0f);
        q = glm::vec3(q.x < g.max_index_.x ? q.x : g.max_index_.x, q.y < g.max_index_.y ? q.y : g.max_index_.y,
                      q.z < g.max_index_.z ? q.z : g.max_index_.z);
        const glm::ivec3 i0 = glm::min(glm::ivec3(q), g.last_cell_);
        fx[j] = q.x - float(i0.x);
        fy[j] = q.y - float(i0.y);
        fz[j] = q.z - float(i0.z);
        corner[j] = i0;
        base[j] = std::ptrdiff_t(i0.z) * slice + std::ptrdiff_t(i0.y) * row + i0.x;
        inside[j] = central && glm::all(glm::greaterThanEqual(i0, lo)) && glm::all(glm::lessThanEqual(i0, hi));
    }
    // Central differences at the borders in float, Sobel by the exact fetch's corners.
    const glm::vec3 inv_h = 2.0f * g.inv2h_;
    auto border = [&](int l) {
        const glm::vec3 f(fx[l], fy[l], fz[l]);
        return central ? central_at_border(data, g.dims_, corner[l], g.step_, f, inv_h)
                       : glm::vec4(g.sample_exact(corner[l], glm::dvec3(f)));
    };
    int j = 0;
#if defined(__SSE4_1__)
    const __m128 scale = _mm_setr_ps(1.0f, g.inv2h_.x, g.inv2h_.y, g.inv2h_.z);
    auto at = [&](int l) {
        if (inside[l]) return central_on_the_fly_sse(data + base[l], row, slice, fx[l], fy[l], fz[l], scale);
        const glm::vec4 s = border(l);
        return _mm_loadu_ps(&s.x);
    };
    j = sse::store_rows_as_columns(at, n, value, gx, gy, gz);
    for (; j < n; ++j) {
        alignas(16) float s[4];
        _mm_store_ps(s, at(j));
        value[j] = s[0];
        gx[j] = s[1];
        gy[j] = s[2];
        gz[j] = s[3];
    }
#else
    for (; j < n; ++j) {
        const glm::vec3 f(fx[j], fy[j], fz[j]);
        const glm::vec4 s = inside[j] ? central_on_the_fly(data + base[j], row, slice, f, g.inv2h_) : border(j);
        value[j] = s.x;
        gx[j] = s.y;
        gy[j] = s.z;
        gz[j] = s.w;
    }
#endif
}

glm::dvec4 GradientVolume::sample_exact(glm::ivec3 i0, glm::dvec3 f) const {
    glm::dvec4 c[2][2][2];  // the eight corners' (value, gradient), [z][y][x]
    const glm::ivec3 n = dims_;
    if (glm::all(glm::greaterThanEqual(i0, glm::ivec3(1))) && glm::all(glm::lessThan(i0 + 2, n))) {
        // Away from the borders the operator needs no clamping: the 4^3 voxels around the
        // cell, read once, give all eight corners (the same differences as
        // GradientOperator::derivative, which the reference would otherwise evaluate with its
        // border handling 24 times per sample).
        double b[64];
        op_.volume().voxels().visit([&](const auto* data) {
            for (int z = 0; z < 4; ++z)
                for (int y = 0; y < 4; ++y) {
                    const auto* row = data + index(i0.x - 1, i0.y - 1 + y, i0.z - 1 + z);
                    for (int x = 0; x < 4; ++x) b[z * 16 + y * 4 + x] = double(row[x]);
                }
        });
        const int stride[3] = {1, 4, 16};
        const glm::dvec3 inv2h = 0.5 / op_.volume().spacing();
        for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 2; ++x) {
                    const int at = (z + 1) * 16 + (y + 1) * 4 + (x + 1);
                    glm::dvec4& out = c[z][y][x];
                    out.x = b[at];
                    for (int axis = 0; axis < 3; ++axis) {
                        const int se = stride[axis], su = stride[(axis + 1) % 3], sw = stride[(axis + 2) % 3];
                        double d = b[at + se] - b[at - se];
                        if (op_.sobel()) {
                            d = 0.0;
                            for (int u = -1; u <= 1; ++u)
                                for (int w = -1; w <= 1; ++w) {
                                    const int o = at + u * su + w * sw;
                                    d += (u == 0 ? 2.0 : 1.0) * (w == 0 ? 2.0 : 1.0) * (b[o + se] - b[o - se]);
                                }
                            d /= 16.0;
                        }
                        out[axis + 1] = d * inv2h[axis];
                    }
                }
    } else {
        // The +1 corner is the same voxel along single-voxel axes, as the cells' zero steps.
        const glm::ivec3 i1 = i0 + glm::ivec3(glm::notEqual(step_, glm::ivec3(0)));
        for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 2; ++x) c[z][y][x] = op_.cell(x ? i1.x : i0.x, y ? i1.y : i0.y, z ? i1.z : i0.z);
    }
    auto mix = [](const glm::dvec4& a, const glm::dvec4& b, double t) { return a + (b - a) * t; };
    const glm::dvec4 c00 = mix(c[0][0][0], c[0][0][1], f.x);
    const glm::dvec4 c10 = mix(c[0][1][0], c[0][1][1], f.x);
    const glm::dvec4 c01 = mix(c[1][0][0], c[1][0][1], f.x);
    const glm::dvec4 c11 = mix(c[1][1][0], c[1][1][1], f.x);
    return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
}

}  // namespace vs
