// The volume-seed matte B(p): cos^2 falloff around each seed, times the virtual cut-away.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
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

// beta(d, r) as a function of u = d^2 / r^2 in [0, 1): smooth in u (its slope tends to -pi^2/4
// at u = 0), so 1024 intervals with linear interpolation are within 1e-6 of cos^2, and a
// sample needs neither sqrt nor cos. The fast (float) path uses it; the reference uses cos.
class FalloffTable {
public:
    static constexpr int kSize = 1024;
    static const FalloffTable& instance();
    float operator()(float u) const {
        if (!(u < 1.0f)) return 0.0f;
        const float x = std::max(u, 0.0f) * float(kSize);
        const int i = int(x);
        return v_[i] + (v_[i + 1] - v_[i]) * (x - float(i));
    }

private:
    FalloffTable();
    float v_[kSize + 1];
};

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
        if constexpr (std::is_same_v<T, float>) return weight_fast(p, value);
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
    // weight() in float through the falloff table (d^2 / r^2, no sqrt, no cos).
    float weight_fast(const glm::vec3& p, float value) const {
        const FalloffTable& falloff = FalloffTable::instance();
        float best = 0.0f;
        const bool cut_here = cut && (!selective || (value >= float(cut_lo) && value <= float(cut_hi)));
        const float inv_rcut2 = r_cut > 0 ? float(1.0 / (r_cut * r_cut)) : 0.0f;
        for (const Seed& s : seeds) {
            if (!(s.radius > 0.0)) continue;
            const glm::vec3 d = p - glm::vec3(s.position);
            float b = std::isinf(s.radius) ? 1.0f : falloff(glm::dot(d, d) / float(s.radius * s.radius));
            if (b > 0.0f && cut_here) {
                const float delta = glm::dot(d, glm::vec3(cut_normal));
                if (delta < 0.0f) b *= r_cut > 0 ? falloff(delta * delta * inv_rcut2) : 0.0f;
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
