// Trilinear interpolation of a Volume's raw values, for tools that need a value but no gradient.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "core/volume/volume.h"

namespace vs {

// The value at voxel-space point q (voxel centres at integers), clamped to the data box.
// Single-voxel axes are constant along themselves.
inline float sample_trilinear(const Volume& v, glm::dvec3 q) {
    const glm::ivec3 n = v.dims();
    int i0[3], i1[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
        const double c = std::clamp(q[a], 0.0, double(n[a] - 1));
        i0[a] = std::min(int(c), std::max(n[a] - 2, 0));
        i1[a] = std::min(i0[a] + 1, n[a] - 1);
        f[a] = c - i0[a];
    }
    auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    auto row = [&](int j, int k) { return lerp(v.at(i0[0], j, k), v.at(i1[0], j, k), f[0]); };
    const double c0 = lerp(row(i0[1], i0[2]), row(i1[1], i0[2]), f[1]);
    const double c1 = lerp(row(i0[1], i1[2]), row(i1[1], i1[2]), f[1]);
    return float(lerp(c0, c1, f[2]));
}

}  // namespace vs
