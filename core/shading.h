// The paper's Phong model with depth cueing (eq. 3), evaluated from a gradient.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/scene.h"

namespace vs {

struct Shader {
    double ka, kd, ks, m;
    bool two_sided, depth_cue;
    double k;
    glm::dvec3 light;      // world space, unit
    double min_gradient;   // |grad| at or below this has no normal: ambient only

    // S(i) = (kd N.L + ks (H.N)^m + ka) / (d + k); `eye` is E (unit, toward the viewer),
    // `depth` the depth-cue distance d in [0,1].
    template <class T>
    T shade(const glm::vec<3, T>& gradient, const glm::vec<3, T>& eye, T depth) const {
        // Rounding can put a sample a hair outside the bounding sphere; d is clamped to [0, 1].
        const T divisor = depth_cue ? std::clamp(depth, T(0), T(1)) + T(k) : T(1);
        T s = T(ka);
        const T g = glm::length(gradient);
        if (g > T(min_gradient) && (kd != 0.0 || ks != 0.0)) {
            const glm::vec<3, T> n = -gradient / g;
            const glm::vec<3, T> l(light);
            if (kd != 0.0) s += T(kd) * facing(glm::dot(n, l));
            if (ks != 0.0) {
                const glm::vec<3, T> h_sum = eye + l;
                const T h_len = glm::length(h_sum);
                // E = -L has no half vector: the highlight is then taken as zero.
                if (h_len > T(1e-12)) s += T(ks) * power(facing(glm::dot(h_sum / h_len, n)));
            }
        }
        return s / divisor;
    }
    // The largest S any sample can take; scales the 16-bit shade in the sample cache.
    double max_shade() const { return (ka + kd + ks) / (depth_cue ? k : 1.0); }

private:
    // x^m; the usual small integer exponents by repeated squaring, far cheaper than pow().
    template <class T>
    T power(T x) const {
        if (m >= 0.0 && m <= 64.0 && m == std::floor(m)) {
            T result = T(1);
            for (unsigned e = unsigned(m); e; e >>= 1, x *= x)
                if (e & 1u) result *= x;
            return result;
        }
        return std::pow(x, T(m));
    }
    template <class T>
    T facing(T c) const {
        c = two_sided ? std::abs(c) : std::max(c, T(0));
        return std::min(c, T(1));
    }
};

}  // namespace vs
