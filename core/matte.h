// The volume-seed matte B(p): cos^2 falloff around each seed, times the virtual cut-away.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/camera.h"
#include "core/scene.h"

namespace vs {

// beta(d, r) = cos^2(pi d / 2r) for d < r, else 0; r <= 0 gives 0, r = inf gives 1.
template <class T>
T seed_falloff(T d, T r) {
    if (!(r > T(0))) return T(0);
    if (std::isinf(r)) return T(1);
    if (d >= r) return T(0);
    const T c = std::cos(T(std::numbers::pi) * d / (T(2) * r));
    return c * c;
}

struct Matte {
    bool active = false;      // matte enabled; with no seeds B = 0 everywhere, so gamma = mn (DESIGN §3)
    bool enhance = true;      // apply gamma to opacity
    bool desaturate = false;
    double mn = 1.0, mx = 1.0;
    std::vector<Seed> seeds;
    bool cut = false;
    glm::dvec3 cut_normal{0, 1, 0};  // unit, away from the viewer
    double r_cut = 2.0;
    bool selective = false;
    double cut_lo = 0, cut_hi = 0;

    static Matte from_scene(const Scene& scene, double voxel_step);

    // B(p) = max_k beta(|p - s_k|, r_k) cut_k(p); `value` is V for the selective cut.
    template <class T>
    T weight(const glm::vec<3, T>& p, T value) const {
        T best = T(0);
        const bool cut_here = cut && (!selective || (value >= T(cut_lo) && value <= T(cut_hi)));
        for (const Seed& s : seeds) {
            const glm::vec<3, T> d = p - glm::vec<3, T>(s.position);
            T b = seed_falloff(glm::length(d), T(s.radius));
            if (b > T(0) && cut_here) {
                const T delta = glm::dot(d, glm::vec<3, T>(cut_normal));
                if (delta < T(0)) b *= seed_falloff(-delta, T(r_cut));
            }
            best = std::max(best, b);
        }
        return best;
    }
    template <class T>
    T gamma(T b) const {
        return enhance ? T(mn) + T(mx - mn) * b : T(1);
    }
};

// Parameter interval [t0, t1] along a ray inside a seed's sphere; false when it misses.
bool ray_sphere_interval(const Ray& ray, glm::dvec3 centre, double radius, double& t0, double& t1);

}  // namespace vs
