// Central-difference and Sobel gradients in double, world units, one-sided at the borders.
#pragma once

#include <algorithm>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs {

// The one definition of the gradient operator (core/README.md, Sampling): the compact cells
// are built from it, and the reference mode evaluates it on the fly in double from the
// Volume's own values, so the reference never sees the cells' quantisation.
class GradientOperator {
public:
    GradientOperator(const Volume& volume, GradientMethod method)
        : v_(volume), n_(volume.dims()), spacing_(volume.spacing()), sobel_(method == GradientMethod::sobel) {}

    // (value, dv/dx, dv/dy, dv/dz) at voxel (i, j, k), which must lie inside the grid.
    glm::dvec4 cell(int i, int j, int k) const {
        return {double(v_.at(i, j, k)), derivative(i, j, k, 0), derivative(i, j, k, 1), derivative(i, j, k, 2)};
    }

    // d/daxis at (i, j, k): the difference across the voxel (one-sided at a border, none along
    // a single-voxel axis), for Sobel averaged over the 3x3 neighbours across the other two
    // axes with weights (1, 2, 1) x (1, 2, 1).
    double derivative(int i, int j, int k, int axis) const {
        const glm::ivec3 p(i, j, k);
        const double h = span(p[axis], n_[axis]);
        if (h == 0.0) return 0.0;
        glm::ivec3 e(0), u(0), w(0);
        e[axis] = 1;
        u[(axis + 1) % 3] = 1;
        w[(axis + 2) % 3] = 1;
        double sum = 0.0, weight = 0.0;
        for (int a = -1; a <= 1; ++a) {
            for (int b = -1; b <= 1; ++b) {
                if (!sobel_ && (a != 0 || b != 0)) continue;
                const double wt = (a == 0 ? 2.0 : 1.0) * (b == 0 ? 2.0 : 1.0);
                const glm::ivec3 q = p + u * a + w * b;
                const glm::ivec3 hi = glm::min(q + e, n_ - 1), lo = glm::max(q - e, glm::ivec3(0));
                sum += wt * (at(hi) - at(lo));
                weight += wt;
            }
        }
        return sum / weight / (h * spacing_[axis]);
    }

    bool sobel() const { return sobel_; }
    const Volume& volume() const { return v_; }

private:
    // The distance in voxels between the two samples a difference spans: 2 inside, 1 at a
    // border, 0 along a single-voxel axis.
    static double span(int i, int count) { return double(std::min(i + 1, count - 1) - std::max(i - 1, 0)); }
    double at(glm::ivec3 q) const {
        return double(v_.at(std::clamp(q.x, 0, n_.x - 1), std::clamp(q.y, 0, n_.y - 1), std::clamp(q.z, 0, n_.z - 1)));
    }

    const Volume& v_;
    glm::ivec3 n_;
    glm::dvec3 spacing_;
    bool sobel_;
};

}  // namespace vs
