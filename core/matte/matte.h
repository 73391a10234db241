// The volume-seed matte B(p): cos^2 falloff around each seed, times the virtual cut-away.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <type_traits>
#include <vector>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/labels/label_mix.h"
#include "core/view/camera.h"
#include "core/scene/scene.h"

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

// beta(d, r) as a function of u = d^2 / r^2: (1 + cos(pi sqrt(u))) / 2, zero from u = 1 on.
// It is entire in u (cos(pi sqrt(u)) = sum (-pi^2 u)^k / (2k)!), so its Taylor polynomial of
// degree 9 is within 2e-7 of cos^2 on [0, 1] in float: no sqrt, no cos, no table to gather
// from, just FMAs the vectoriser can use. Selects, not branches, and NaN gives 0. The fast
// (float) paths use it; the reference uses cos.
inline constexpr float kSeedFalloffTaylor[] = {1.0f,
                                               -2.4674011002723395f,
                                               2.029356063208384f,
                                               -0.6676313844272946f,
                                               0.11766531517944656f,
                                               -0.012903445695007025f,
                                               0.000964787154701961f,
                                               -5.2319052462422825e-05f,
                                               2.151534793516472e-06f,
                                               -6.93947623110688e-08f};
[[gnu::always_inline]] inline float seed_falloff_sq(float u) {
    const float* c = kSeedFalloffTaylor;
    const float x = u > 0.0f ? (u < 1.0f ? u : 1.0f) : 0.0f;
    float p = c[9];
    for (int k = 8; k >= 0; --k) p = p * x + c[k];
    p = p > 0.0f ? p : 0.0f;
    return u < 1.0f ? p : 0.0f;
}

#if defined(__AVX2__) && defined(__FMA__)
// seed_falloff_sq at eight u: its selects and its FMAs (which the compiler makes of p * x + c
// where the target has them), so the same bits, for kernels that keep B in registers.
[[gnu::always_inline]] inline __m256 seed_falloff_sq(__m256 u) {
    const float* c = kSeedFalloffTaylor;
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
    const __m256 x = _mm256_and_ps(_mm256_cmp_ps(u, zero, _CMP_GT_OQ), _mm256_min_ps(u, one));
    __m256 p = _mm256_set1_ps(c[9]);
    for (int k = 8; k >= 0; --k) p = _mm256_fmadd_ps(p, x, _mm256_set1_ps(c[k]));
    p = _mm256_max_ps(p, zero);
    return _mm256_and_ps(_mm256_cmp_ps(u, one, _CMP_LT_OQ), p);
}
#endif

struct Matte {
    bool active = false;      // matte enabled; with no seeds B = 0 everywhere, so gamma = mn
    bool enhance = true;      // apply gamma to opacity
    bool desaturate = false;
    double mn = 1.0, mx = 1.0;
    std::vector<Seed> seeds;
    bool cut = false;
    // The cut plane normal of seeds without their own (unit, away from the viewer); a seed's own
    // cut_normal, when it has one, is unit too (from_scene normalises it).
    glm::dvec3 cut_normal{0, 1, 0};
    double r_cut = 2.0;
    bool selective = false;
    double cut_lo = 0, cut_hi = 0;
    // What gamma falls to in front of a seed's plane, deep inside its sphere: f in
    // core/README.md, "Cuts that remove"; null, or equal to m0(), changes nothing (the paper).
    std::optional<double> floor;
    // Some seed has its own opacity or colour map (core/README.md, "Seeds with their own maps").
    bool seed_maps = false;
    // The label rules (core/README.md, Labels), kept only where a label map is drawn: seed k
    // acts on label seed_labels[k] alone (0, or past the end: on every label), and with
    // cut_labels set the cut applies only to the labels it marks (cut_labels[l] != 0).
    std::vector<std::uint16_t> seed_labels;
    std::vector<std::uint8_t> cut_labels;

    static Matte from_scene(const Scene& scene, double voxel_step);

    // The plane normal seed s cuts with.
    const glm::dvec3& normal_of(const Seed& s) const { return s.cut_normal ? *s.cut_normal : cut_normal; }
    // gamma's ends: m0 where B = 0, m1 where B = 1 (1 and 1 without enhancement).
    double m0() const { return enhance ? mn : 1.0; }
    double m1() const { return enhance ? mx : 1.0; }
    // The cut lowers gamma in front of the planes toward a floor other than m0: C matters.
    bool removes() const { return cut && f() != m0(); }
    double f() const { return floor.value_or(m0()); }
    // Samples need more than B: C, the seeds' own maps or the label rules (the general blend,
    // not gamma(B)).
    bool blends() const { return seed_maps || removes() || label_rules(); }

    std::uint16_t seed_label(int k) const {
        return k >= 0 && std::size_t(k) < seed_labels.size() ? seed_labels[std::size_t(k)] : 0;
    }
    bool label_rules() const {
        if (!cut_labels.empty()) return true;
        for (std::uint16_t l : seed_labels)
            if (l != 0) return true;
        return false;
    }
    // Without a label map drawn there are no labels to restrict anything to.
    void drop_label_rules() {
        seed_labels.clear();
        cut_labels.clear();
    }
    // Seed k's beta_k and w_k at a sample of labels `m` under the label rules: the cut takes
    // away only the share of the sample in the labels it applies to, and a seed restricted to
    // a label acts only by that label's share.
    template <class T>
    void apply_label_rules(int k, const LabelMix& m, T& beta, T& w) const {
        if (!cut_labels.empty()) {
            const T cut_share = label_share<T>(m, [&](std::uint16_t l) { return l < cut_labels.size() && cut_labels[l]; });
            w = beta - (beta - w) * cut_share;
        }
        if (const std::uint16_t only = seed_label(k)) {
            const T share = label_share<T>(m, [&](std::uint16_t l) { return l == only; });
            beta *= share;
            w *= share;
        }
    }

    // B(p) = max_k beta(|p - s_k|, r_k) cut_k(p), exactly (cos); `value` is V for the
    // selective cut. The float paths use MatteAlongRay instead.
    template <class T>
    T weight(const glm::vec<3, T>& p, T value) const {
        T best = T(0);
        for (const Seed& s : seeds) best = std::max(best, seed_weight(s, p, value).w);
        return best;
    }
    // One seed's beta_k (its sphere's falloff) and w_k = beta_k cut_k at p, exactly.
    template <class T>
    struct SeedWeight {
        T beta, w;
    };
    template <class T>
    SeedWeight<T> seed_weight(const Seed& s, const glm::vec<3, T>& p, T value) const {
        const glm::vec<3, T> d = p - glm::vec<3, T>(s.position);
        const T b = seed_falloff(glm::length(d), T(s.radius));
        T w = b;
        if (b > T(0) && cuts(value)) {
            const T delta = glm::dot(d, glm::vec<3, T>(normal_of(s)));
            if (delta < T(0)) w *= seed_falloff(-delta, T(r_cut));
        }
        return {b, w};
    }
    // Whether the cut applies to a sample of this value.
    template <class T>
    bool cuts(T value) const {
        return cut && (!selective || (value >= T(cut_lo) && value <= T(cut_hi)));
    }
    // The parameter interval [t0, t1] along a ray outside which this seed changes nothing: its
    // sphere, and with a cut that applies to every value and does not remove (floor = m0), only
    // the part no further than r_cut in front of the cut plane (further in front w_k = 0, and C,
    // which is not 0 there, is multiplied by f - m0 = 0). False when the seed cannot touch the ray.
    // A cut by labels acts only on part of the samples, so it bounds nothing, as a cut by values.
    bool support(const Ray& ray, const Seed& seed, double& t0, double& t1) const;

    template <class T>
    T gamma(T b) const {
        return enhance ? T(mn) + T(mx - mn) * b : T(1);
    }
    // gamma = base + (m1 - base) B with base = m0 + (f - m0) C; gamma(b) where C = 0.
    template <class T>
    T gamma(T b, T c) const {
        const T base = T(m0()) + T(f() - m0()) * c;
        return base + (T(m1()) - base) * b;
    }
};

// The classification a sample takes before the matte scales it (core/README.md, "Seeds with their
// own maps"): `global` (rgb, opacity) blended by B with the seeds' own maps, given S = sum_k w_k,
// and over the seeds with their own maps only, s_own = sum w_k, a_own = sum w_k a_k and
// ac_own = sum w_k a_k c_k (seeds on the global maps take a_g and c_g). The colour is
// opacity-weighted, so a transparent map lends no colour; outside every seed (S = 0) it is `global`.
template <class T>
glm::vec<4, T> blend_seed_maps(const glm::vec<4, T>& global, T b, T s, T s_own, T a_own,
                               const glm::vec<3, T>& ac_own) {
    if (!(s > T(0))) return global;
    const T ag = global.w;
    const glm::vec<3, T> cg(global);
    const T rest = std::max(s - s_own, T(0));  // the global maps' share of the seeds
    const T a = (T(1) - b) * ag + b * (a_own + rest * ag) / s;
    const glm::vec<3, T> ac = cg * ((T(1) - b) * ag) + (ac_own + cg * (rest * ag)) * (b / s);
    return {a > T(0) ? ac / a : cg, a};
}

// B along one ray in float, for the seeds whose support meets it. Along the ray the squared
// distance to a seed is (t - t_c)^2 + h^2 (t_c the closest approach, h^2 its squared distance,
// both found once per ray in double, so nothing large cancels in float), and the cut's signed
// distance is affine in t: a sample costs a few multiplies and two falloff polynomials, with
// no sqrt, cos, table or division. Rays meeting more than kInline seeds fall back to the exact weight.
class MatteAlongRay {
public:
    static constexpr int kInline = 4;
    void reset(const Matte& m, const Ray& ray);
    // Adds seed number `index` of the matte (its own maps are looked up by that number).
    void add(const Seed& seed, int index = -1);
    [[gnu::always_inline]] float weight(float t, float value) const {
        if (overflow_) return float(matte_->weight(ray_.origin + ray_.dir * double(t), double(value)));
        const bool cut_here = matte_->cuts(value);
        float best = 0.0f;
        for (int k = 0; k < count_; ++k) {
            const Term& term = terms_[std::size_t(k)];
            const float dt = t - term.t_closest;
            float b = term.whole ? 1.0f : seed_falloff_sq((dt * dt + term.h2) * term.inv_r2);
            if (b > 0.0f && cut_here) {
                const float delta = term.delta0 + term.delta_rate * t;
                if (delta < 0.0f) b *= cut_zero_ ? 0.0f : seed_falloff_sq(delta * delta * inv_rcut2_);
            }
            best = std::max(best, b);
        }
        return best;
    }

    // weight() for n samples at parameters t[] with values v[], into b[]: one vectorised pass
    // per seed over the samples (see seed_weights).
    void weights(const float* t, const float* v, int n, float* b) const;

    // Whether weights() has a form on eight lanes (weights_of_eight): no more seeds on the ray
    // than kInline.
    bool weights_in_lanes() const { return !overflow_; }
#if defined(__AVX2__) && defined(__FMA__)
    // weights() at eight parameters t and values v where weights_in_lanes(): sphere_weights' or,
    // with a cut, seed_weights' arithmetic (their selects, and the FMAs the compiler makes of
    // them), so the same bits, for kernels that keep B in registers.
    [[gnu::always_inline]] __m256 weights_of_eight(__m256 t, __m256 v) const {
        const __m256 ones = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
        auto set = [](float x) { return _mm256_set1_ps(x); };
        auto one_where = [&](__m256 mask) { return _mm256_and_ps(mask, ones); };
        const bool cut = matte_->cut;
        const float selective = matte_->selective ? 1.0f : 0.0f;
        const __m256 lo = set(float(matte_->cut_lo)), hi = set(float(matte_->cut_hi));
        __m256 b = zero;
        for (int k = 0; k < count_; ++k) {
            const Term& term = terms_[std::size_t(k)];
            const __m256 dt = _mm256_sub_ps(t, set(term.t_closest));
            const __m256 beta = seed_falloff_sq(
                _mm256_mul_ps(_mm256_fmadd_ps(dt, dt, set(term.h2)), set(term.whole ? 0.0f : term.inv_r2)));
            if (!cut) {
                b = _mm256_max_ps(b, beta);
                continue;
            }
            // seed_term_at's w: beta times the cut's falloff where the cut applies (in front of
            // the plane, and for a selective cut inside its values), else beta.
            const __m256 delta = _mm256_fmadd_ps(set(term.delta_rate), t, set(term.delta0));
            const __m256 cut_u = _mm256_mul_ps(_mm256_mul_ps(delta, delta), set(inv_rcut2_));
            const __m256 kept = _mm256_mul_ps(seed_falloff_sq(cut_u), set(cut_zero_ ? 0.0f : 1.0f));
            const __m256 in_range = _mm256_mul_ps(one_where(_mm256_cmp_ps(v, lo, _CMP_GE_OQ)),
                                                  one_where(_mm256_cmp_ps(v, hi, _CMP_LE_OQ)));
            const __m256 cut_here = _mm256_fmadd_ps(in_range, set(selective), set(1.0f - selective));
            const __m256 applies = _mm256_mul_ps(cut_here, one_where(_mm256_cmp_ps(delta, zero, _CMP_LT_OQ)));
            b = _mm256_max_ps(b, _mm256_mul_ps(beta, _mm256_fmadd_ps(kept, applies, _mm256_sub_ps(ones, applies))));
        }
        return b;
    }
#endif

    // Every seed added, one by one, for the general blend (Matte::blends): how many, which seed
    // of the matte each is, and its beta_k and w_k at n samples (t[], v[]) into beta[] and w[].
    // Unlike weight(), no seed falls back to the exact B: past kInline they are kept here too.
    int seed_count() const { return count_ + int(extra_.size()); }
    int seed_index(int k) const { return term(k).seed; }
    void seed_terms(int k, const float* t, const float* v, int n, float* beta, float* w) const;

private:
    struct Term {
        float t_closest, h2, inv_r2;
        bool whole;                 // r = inf: beta = 1
        float delta0, delta_rate;   // (p(t) - s) . n = delta0 + delta_rate t
        int seed;                   // its index in the matte's seeds
    };
    const Term& term(int k) const { return k < count_ ? terms_[std::size_t(k)] : extra_[std::size_t(k - count_)]; }
    const Matte* matte_ = nullptr;
    Ray ray_;
    std::array<Term, kInline> terms_{};
    std::vector<Term> extra_;  // seeds past kInline, kept only when the matte blends
    int count_ = 0;
    bool overflow_ = false;
    bool cut_zero_ = false;  // r_cut = 0: the front half-space is cut completely
    float inv_rcut2_ = 0.0f;
};

// Parameter interval [t0, t1] along a ray inside a seed's sphere; false when it misses.
bool ray_sphere_interval(const Ray& ray, glm::dvec3 centre, double radius, double& t0, double& t1);

}  // namespace vs
