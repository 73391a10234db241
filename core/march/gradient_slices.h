// A slice's values and float gradients row by row, shared by the measuring pass and the cell build.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/march/cell_quantisation.h"
#include "core/march/gradient_operator.h"
#include "core/volume/volume.h"

namespace vs {

// Calls row(j, first, interior) for every row j of slice k (`first` its first voxel index):
// when `interior`, voxels 1 .. n.x - 2 need none of the operator's border handling (the same
// differences with direct offsets, in loops that vectorise) and only voxels 0 and n.x - 1 do;
// otherwise every voxel of the row does.
template <class Row>
void for_each_row(glm::ivec3 n, int k, const Row& row) {
    const bool fast_slice = k > 0 && k + 1 < n.z && n.x > 2 && n.y > 2;
    for (int j = 0; j < n.y; ++j)
        row(j, (std::size_t(k) * n.y + j) * n.x, fast_slice && j > 0 && j + 1 < n.y);
}

// Calls row(first, value, gx, gy, gz) for every row of slice k, the arrays holding the row's
// values and float gradients (n.x each, `first` the row's first voxel index).
template <class Row>
void slice_gradients(const Volume& v, const GradientOperator& op, int k, const Row& row) {
    const glm::ivec3 n = v.dims();
    std::vector<float> buffer(4 * std::size_t(n.x));
    float* __restrict value = buffer.data();
    float* __restrict gx = value + n.x;
    float* __restrict gy = gx + n.x;
    float* __restrict gz = gy + n.x;
    const glm::dvec3 inv2h = 0.5 / v.spacing();
    const std::ptrdiff_t sy = n.x, sz = std::ptrdiff_t(n.x) * n.y;
    // The operator's Sobel difference along offset se, weights (1, 2, 1) across su and sw.
    auto sobel = [](const auto* p, std::ptrdiff_t se, std::ptrdiff_t su, std::ptrdiff_t sw) {
        double sum = 0.0;
        for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b) {
                const auto* q = p + a * su + b * sw;
                sum += (a == 0 ? 2.0 : 1.0) * (b == 0 ? 2.0 : 1.0) * (double(q[se]) - double(q[-se]));
            }
        return sum / 16.0;
    };
    for_each_row(n, k, [&](int j, std::size_t first, bool interior) {
        auto general = [&](int i) {
            const glm::dvec4 c = op.cell(i, j, k);
            value[i] = float(c.x);
            gx[i] = float(c.y);
            gy[i] = float(c.z);
            gz[i] = float(c.w);
        };
        if (interior) {
            general(0);
            general(n.x - 1);
            v.voxels().visit([&](const auto* data) {
                const auto* d = data + first;
                if (op.sobel()) {
                    for (int i = 1; i + 1 < n.x; ++i) {
                        value[i] = d[i];
                        gx[i] = float(sobel(d + i, 1, sy, sz) * inv2h.x);
                        gy[i] = float(sobel(d + i, sy, sz, 1) * inv2h.y);
                        gz[i] = float(sobel(d + i, sz, 1, sy) * inv2h.z);
                    }
                } else {
                    for (int i = 1; i + 1 < n.x; ++i) {
                        value[i] = d[i];
                        gx[i] = float((d[i + 1] - d[i - 1]) * inv2h.x);
                        gy[i] = float((d[i + sy] - d[i - sy]) * inv2h.y);
                        gz[i] = float((d[i + sz] - d[i - sz]) * inv2h.z);
                    }
                }
            });
        } else {
            for (int i = 0; i < n.x; ++i) general(i);
        }
        row(first, value, gx, gy, gz);
    });
}

// The first pass over the volume: what the cells' integers stand for (gradient_measure.cpp). A
// part (Volume::part) with its whole grid's measure takes that (WholeCells).
CellQuantisation measure_cells(const Volume& v, const GradientOperator& op);

// What measure_cells measures: the largest gradient component under `method` and whether every
// value is an integer; for a part, over the voxels it owns only, so that combining every part's
// (largest of the maxima, all integral) gives the whole grid's (WholeCells).
struct CellMeasure {
    float max_gradient = 0.0f;
    bool integral = true;
};
CellMeasure measure_gradients(const Volume& v, GradientMethod method);

}  // namespace vs
