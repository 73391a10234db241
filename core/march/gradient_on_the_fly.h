// The on-the-fly gradient kernel: value and central-difference gradient of one sample straight from the voxels, at their own width.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace vs {

// (value, dv/dx, dv/dy, dv/dz) at fractions f of the cell whose first corner is p, for a cell
// whose 4^3 neighbourhood lies inside the grid (no border handling needed; core/README.md,
// Sampling): the central difference at each of the eight corners, exactly as the cells are
// built from, blended trilinearly. Each difference blends as one lerp, so the gradient along x
// is lerp(d(1) - d(-1), d(2) - d(0), fx) per row, then blended across the rows like the value.
// 32 voxels, each read once and widened from T (uint8_t ... float) to float. inv2h is
// 1 / (2 spacing). Equals the float blend of unquantised cells up to float rounding (the cells
// multiply by inv2h per corner, this once at the end).
template <class T>
[[gnu::always_inline]] inline glm::vec4 central_on_the_fly(const T* __restrict p, std::ptrdiff_t row,
                                                          std::ptrdiff_t slice, glm::vec3 f, glm::vec3 inv2h) {
    auto at = [&](std::ptrdiff_t o) { return float(p[o]); };
    auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
    float value[2][2], gx[2][2], gy[2][2], gz[2][2];  // per (z, y) row, blended along x
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y) {
            const std::ptrdiff_t o = z * slice + y * row;
            const float a = at(o - 1), b = at(o), c = at(o + 1), d = at(o + 2);
            value[z][y] = lerp(b, c, f.x);
            gx[z][y] = lerp(c - a, d - b, f.x);
            gy[z][y] = lerp(at(o + row) - at(o - row), at(o + 1 + row) - at(o + 1 - row), f.x);
            gz[z][y] = lerp(at(o + slice) - at(o - slice), at(o + 1 + slice) - at(o + 1 - slice), f.x);
        }
    auto blend = [&](const float (&r)[2][2]) {
        return lerp(lerp(r[0][0], r[0][1], f.y), lerp(r[1][0], r[1][1], f.y), f.z);
    };
    return {blend(value), blend(gx) * inv2h.x, blend(gy) * inv2h.y, blend(gz) * inv2h.z};
}

}  // namespace vs
