// The measuring pass before the cells are built: the gradient's largest component, and whether the values are integers.
#include "core/march/gradient_slices.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/util/parallel_for.h"

namespace vs {

// The first pass: the largest gradient component, and whether every value - min is an
// integer (tested as: the minimum and every value are integers). For central differences the
// interior needs no gradients at all: a component there is float(float(d[+1] - d[-1]) * inv2h)
// as slice_gradients computes it, which rounds monotonically in |d[+1] - d[-1]|, so the largest
// one is the largest absolute difference along the axis times inv2h, exactly. That leaves a
// loop of subtractions and maxima the compiler vectorises (the build's two passes cost about
// 1.15x one, against 1.9x with the gradients). Sobel, and the voxels that need the operator's border handling, go
// through the gradients themselves.
namespace {

// The largest gradient component and whether every value is an integer, over the whole volume.
CellMeasure measure_volume(const Volume& v, const GradientOperator& op) {
    const glm::ivec3 n = v.dims();
    const int nx = n.x, nz = n.z;
    const glm::dvec3 inv2h = 0.5 / v.spacing();
    const std::ptrdiff_t sy = nx, sz = std::ptrdiff_t(nx) * n.y;
    std::vector<float> slice_max(std::size_t(nz), 0.0f);
    std::vector<std::uint8_t> slice_integral(std::size_t(nz), 1);
    parallel_for(0, nz, [&](int k) {
        float m = 0.0f;
        bool integral = true;
        auto take = [&](float value, float gx, float gy, float gz) {
            m = std::max(m, std::max(std::abs(gx), std::max(std::abs(gy), std::abs(gz))));
            integral &= value == std::floor(value);
        };
        if (op.sobel()) {
            slice_gradients(v, op, k, [&](std::size_t, const float* value, const float* gx, const float* gy, const float* gz) {
                for (int i = 0; i < nx; ++i) take(value[i], gx[i], gy[i], gz[i]);
            });
        } else {
            float dx = 0.0f, dy = 0.0f, dz = 0.0f;  // the interior's largest |d[+1] - d[-1]| per axis
            for_each_row(n, k, [&](int j, std::size_t first, bool interior) {
                auto general = [&](int i) {
                    const glm::dvec4 c = op.cell(i, j, k);
                    take(float(c.x), float(c.y), float(c.z), float(c.w));
                };
                if (!interior) {
                    for (int i = 0; i < nx; ++i) general(i);
                    return;
                }
                general(0);
                general(nx - 1);
                // The absolute differences compared as their bit patterns, which order
                // non-negative finite floats as their values do: GCC vectorises integer maxima,
                // not float ones (it must keep NaN and -0 semantics).
                // Narrow integers convert exactly, and their differences are exact in float
                // as in the build's integer arithmetic; they are integral by type.
                // Locals of the lambda, so the maxima stay in registers and the loop vectorises.
                const std::ptrdiff_t row = sy, slice = sz;
                std::uint32_t rx = 0, ry = 0, rz = 0;
                int non_integral = 0;
                v.voxels().visit([&](const auto* data) {
                    using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
                    const T* __restrict d = data + first;
                    std::uint32_t mx = 0, my = 0, mz = 0;
                    int n_non_integral = 0;
                    for (int i = 1; i + 1 < nx; ++i) {
                        const std::uint32_t ax = std::bit_cast<std::uint32_t>(std::abs(float(d[i + 1]) - float(d[i - 1])));
                        const std::uint32_t ay = std::bit_cast<std::uint32_t>(std::abs(float(d[i + row]) - float(d[i - row])));
                        const std::uint32_t az =
                            std::bit_cast<std::uint32_t>(std::abs(float(d[i + slice]) - float(d[i - slice])));
                        mx = ax > mx ? ax : mx;
                        my = ay > my ? ay : my;
                        mz = az > mz ? az : mz;
                        if constexpr (std::is_floating_point_v<T>) n_non_integral += d[i] != std::floor(d[i]);
                    }
                    rx = mx, ry = my, rz = mz, non_integral = n_non_integral;
                });
                dx = std::max(dx, std::bit_cast<float>(rx));
                dy = std::max(dy, std::bit_cast<float>(ry));
                dz = std::max(dz, std::bit_cast<float>(rz));
                integral &= non_integral == 0;
            });
            m = std::max(m, std::max(float(double(dx) * inv2h.x),
                                     std::max(float(double(dy) * inv2h.y), float(double(dz) * inv2h.z))));
        }
        slice_max[std::size_t(k)] = m;
        slice_integral[std::size_t(k)] = integral;
    });
    const float max_gradient = *std::max_element(slice_max.begin(), slice_max.end());
    const float min = v.range().min;
    const bool integral = min == std::floor(min) &&
                          std::all_of(slice_integral.begin(), slice_integral.end(), [](std::uint8_t b) { return b != 0; });
    return {max_gradient, integral};
}

}  // namespace

CellMeasure measure_gradients(const Volume& v, GradientMethod method) {
    const GradientOperator op(v, method);
    if (!v.part()) return measure_volume(v, op);
    // A part: over the voxels it owns, whose gradients are the whole grid's (the ghost layer
    // holds their neighbours; at the whole grid's border the part's border is the whole's).
    const VolumePart& p = *v.part();
    glm::ivec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
        lo[a] = p.owned.lo[a] - p.held.lo[a];
        hi[a] = (p.on_border(a, true) ? p.whole_dims[a] : p.owned.hi[a]) - p.held.lo[a];
    }
    std::vector<float> slice_max(std::size_t(std::max(hi.z - lo.z, 0)), 0.0f);
    std::vector<std::uint8_t> slice_integral(slice_max.size(), 1);
    parallel_for(lo.z, hi.z, [&](int k) {
        float m = 0.0f;
        bool integral = true;
        for (int j = lo.y; j < hi.y; ++j)
            for (int i = lo.x; i < hi.x; ++i) {
                const glm::dvec4 c = op.cell(i, j, k);
                m = std::max(m, float(std::max({std::abs(c.y), std::abs(c.z), std::abs(c.w)})));
                integral &= c.x == std::floor(c.x);
            }
        slice_max[std::size_t(k - lo.z)] = m;
        slice_integral[std::size_t(k - lo.z)] = integral;
    });
    CellMeasure out;
    out.max_gradient = slice_max.empty() ? 0.0f : *std::max_element(slice_max.begin(), slice_max.end());
    out.integral = std::all_of(slice_integral.begin(), slice_integral.end(), [](std::uint8_t b) { return b != 0; });
    return out;
}

CellQuantisation measure_cells(const Volume& v, const GradientOperator& op) {
    if (v.part()) {
        // A part quantises as the whole grid does, by the measure every part agreed on.
        const WholeCells& w = v.part()->cells;
        const float max = op.sobel() ? w.max_sobel : w.max_central;
        const float min = v.range().min;
        if (max >= 0.0f) return CellQuantisation(v.range(), w.integral && min == std::floor(min), max);
    }
    const CellMeasure m = measure_volume(v, op);
    return CellQuantisation(v.range(), m.integral, m.max_gradient);
}

}  // namespace vs
