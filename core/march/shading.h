// The paper's Phong model with depth cueing (eq. 3), evaluated from a gradient.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/scene/scene.h"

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
        T s;
        shade_lanes(&gradient.x, &gradient.y, &gradient.z, &depth, eye, &s, 1);
        return s;
    }

    // shade() for n samples of one ray (E is the same for all): plain loops over arrays,
    // which the compiler vectorises for the cache fill. Terms whose coefficient is zero are
    // skipped whole, and E + L, the same for every sample, is normalised once.
    template <class T>
    void shade_lanes(const T* __restrict gx, const T* __restrict gy, const T* __restrict gz,
                     const T* __restrict depth, const glm::vec<3, T>& eye, T* __restrict out, int n) const {
        const T gmin = T(min_gradient);
        glm::vec<3, T> h;
        const bool specular = half_vector(eye, h);
        for (int j0 = 0; j0 < n; j0 += kShadeLanes) {
            const int lanes = n - j0 < kShadeLanes ? n - j0 : kShadeLanes;
            // -gradient / |gradient| where |gradient| > min_gradient; elsewhere no normal
            // (lit = 0: ambient only).
            alignas(64) T nx[kShadeLanes], ny[kShadeLanes], nz[kShadeLanes], lit[kShadeLanes];
            for (int j = 0; j < lanes; ++j) {
                const T x = gx[j0 + j], y = gy[j0 + j], z = gz[j0 + j];
                const T g = std::sqrt(x * x + y * y + z * z);
                const bool has_normal = g > gmin;
                const T inv = T(-1) / (has_normal ? g : T(1));
                nx[j] = x * inv;
                ny[j] = y * inv;
                nz[j] = z * inv;
                lit[j] = has_normal ? T(1) : T(0);
            }
            phong_lanes(nx, ny, nz, lit, specular, h, out + j0, lanes);
            if (depth_cue) depth_cue_lanes(depth + j0, out + j0, lanes);
        }
    }

    // The half vector H = normalize(E + L); false when there is no highlight (ks = 0, or
    // E = -L, which has no half vector).
    template <class T>
    bool half_vector(const glm::vec<3, T>& eye, glm::vec<3, T>& h) const {
        const glm::vec<3, T> h_sum = eye + glm::vec<3, T>(light);
        const T h_len = glm::length(h_sum);
        const bool specular = ks != 0.0 && h_len > T(1e-12);
        h = specular ? h_sum / h_len : glm::vec<3, T>(0);
        return specular;
    }

    // ka + kd N.L + ks (H.N)^m (each facing() as two_sided says, the highlight only where
    // `specular`) for n <= kShadeLanes unit normals; lit = 0 marks a sample without a normal,
    // which takes ka alone.
    template <class T>
    void phong_lanes(const T* __restrict nx, const T* __restrict ny, const T* __restrict nz,
                     const T* __restrict lit, bool specular, const glm::vec<3, T>& h, T* __restrict s, int n) const {
        const glm::vec<3, T> l(light);
        const T ambient = T(ka);
        for (int j = 0; j < n; ++j) s[j] = ambient;
        if (kd != 0.0) {
            const T kd_t = T(kd);
            for (int j = 0; j < n; ++j) s[j] += kd_t * lit[j] * facing(nx[j] * l.x + ny[j] * l.y + nz[j] * l.z);
        }
        if (specular) add_specular(nx, ny, nz, lit, h, s, n);
    }

    // s += ks (H.N)^m for n <= kShadeLanes unit normals (lit = 0: none).
    template <class T>
    void add_specular(const T* __restrict nx, const T* __restrict ny, const T* __restrict nz,
                      const T* __restrict lit, const glm::vec<3, T>& h, T* __restrict s, int n) const {
        alignas(64) T c[kShadeLanes];
        for (int j = 0; j < n; ++j) c[j] = facing(nx[j] * h.x + ny[j] * h.y + nz[j] * h.z);
        power_lanes(c, n);
        const T ks_t = T(ks);
        for (int j = 0; j < n; ++j) s[j] += ks_t * lit[j] * c[j];
    }

    // s /= d + k for n samples at depth-cue distances d. Rounding can put a sample a hair
    // outside the bounding sphere; d is clamped to [0, 1].
    template <class T>
    void depth_cue_lanes(const T* __restrict depth, T* __restrict s, int n) const {
        const T cue = T(k);
        for (int j = 0; j < n; ++j) {
            T d = depth[j];
            d = d > T(0) ? d : T(0);
            d = d < T(1) ? d : T(1);
            s[j] /= d + cue;
        }
    }

    static constexpr int kShadeLanes = 16;  // phong_lanes and add_specular take at most this many
    // The largest S any sample can take; scales the 16-bit shade in the sample cache.
    double max_shade() const { return (ka + kd + ks) / (depth_cue ? k : 1.0); }

private:
    // x^m in place (n <= kShadeLanes); the usual small integer exponents by repeated squaring,
    // far cheaper than pow(), with the loop over the exponent's bits outside the loops over
    // lanes. (The last step multiplies into x rather than copying the result back: GCC makes a
    // copy loop a memcpy call, which for 16 floats costs more than the arithmetic.)
    template <class T>
    void power_lanes(T* __restrict x, int n) const {
        if (m >= 0.0 && m <= 64.0 && m == std::floor(m)) {
            unsigned e = unsigned(m);
            if (e == 0) {
                for (int j = 0; j < n; ++j) x[j] = T(1);
                return;
            }
            alignas(64) T result[kShadeLanes];
            for (int j = 0; j < n; ++j) result[j] = T(1);
            for (; e > 1; e >>= 1) {
                if (e & 1u)
                    for (int j = 0; j < n; ++j) result[j] *= x[j];
                for (int j = 0; j < n; ++j) x[j] *= x[j];
            }
            for (int j = 0; j < n; ++j) x[j] *= result[j];  // the top bit
            return;
        }
        for (int j = 0; j < n; ++j) x[j] = std::pow(x[j], T(m));
    }
    template <class T>
    T facing(T c) const {
        c = two_sided ? std::abs(c) : (c > T(0) ? c : T(0));
        return c < T(1) ? c : T(1);
    }
};

}  // namespace vs
