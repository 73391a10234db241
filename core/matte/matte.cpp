// Building the matte from a scene, and the ray-sphere test that bounds where B(p) can be > 0.
#include "matte.h"

#include <algorithm>

namespace vs {

Matte Matte::from_scene(const Scene& scene, double voxel_step) {
    Matte m;
    m.active = scene.matte.enabled;
    m.enhance = scene.matte.enhance_opacity;
    m.desaturate = scene.matte.desaturate;
    m.mn = scene.matte.mn;
    m.mx = scene.matte.mx;
    m.seeds = scene.matte.seeds;
    m.cut = scene.cut.enabled;
    m.cut_normal = glm::normalize(scene.cut.normal);
    for (Seed& seed : m.seeds) {
        if (seed.cut_normal) seed.cut_normal = glm::normalize(*seed.cut_normal);
        m.seed_maps = m.seed_maps || seed.opacity_map || seed.colour_map;
    }
    // The label rules (kept only where a label map is drawn: the render's frame drops them
    // otherwise). A cut by labels marks the labels it applies to: remove_labels (all when
    // empty) but never keep_labels.
    for (const Seed& seed : m.seeds) m.seed_labels.push_back(std::uint16_t(std::clamp(seed.label, 0, 65535)));
    if (!scene.cut.remove_labels.empty() || !scene.cut.keep_labels.empty()) {
        m.cut_labels.assign(65536, scene.cut.remove_labels.empty() ? 1 : 0);
        for (int l : scene.cut.remove_labels)
            if (l >= 0 && l < 65536) m.cut_labels[std::size_t(l)] = 1;
        for (int l : scene.cut.keep_labels)
            if (l >= 0 && l < 65536) m.cut_labels[std::size_t(l)] = 0;
    }
    m.floor = scene.cut.floor;
    m.r_cut = scene.cut.r_cut.value_or(2.0 * voxel_step);
    if (scene.cut.values) {
        m.selective = true;
        m.cut_lo = std::min((*scene.cut.values)[0], (*scene.cut.values)[1]);
        m.cut_hi = std::max((*scene.cut.values)[0], (*scene.cut.values)[1]);
    }
    return m;
}

bool Matte::support(const Ray& ray, const Seed& seed, double& t0, double& t1) const {
    if (!ray_sphere_interval(ray, seed.position, seed.radius, t0, t1)) return false;
    if (!cut || selective || !cut_labels.empty() || std::isinf(r_cut) || removes()) return true;
    // The cut factor is 0 where delta = (p - s) . n <= -r_cut (or < 0 when r_cut is 0); delta
    // is affine along the ray.
    const double limit = -std::max(r_cut, 0.0);
    const glm::dvec3& n = normal_of(seed);
    const double d0 = glm::dot(ray.origin - seed.position, n);
    const double rate = glm::dot(ray.dir, n);
    if (rate == 0.0) return d0 >= limit;
    const double t_plane = (limit - d0) / rate;
    if (rate > 0.0)
        t0 = std::max(t0, t_plane);
    else
        t1 = std::min(t1, t_plane);
    return t0 <= t1;
}

void MatteAlongRay::reset(const Matte& m, const Ray& ray) {
    matte_ = &m;
    ray_ = ray;
    count_ = 0;
    extra_.clear();
    overflow_ = false;
    cut_zero_ = !(m.r_cut > 0.0);
    inv_rcut2_ = m.r_cut > 0.0 ? float(1.0 / (m.r_cut * m.r_cut)) : 0.0f;
}

void MatteAlongRay::add(const Seed& seed, int index) {
    if (count_ == kInline) {
        overflow_ = true;
        // The general blend reads every seed's own weight, so it keeps them all.
        if (!matte_->blends()) return;
    }
    const glm::dvec3 oc = ray_.origin - seed.position;
    const double t_closest = -glm::dot(oc, ray_.dir);
    const double h2 = std::max(glm::dot(oc, oc) - t_closest * t_closest, 0.0);
    Term& term = count_ < kInline ? terms_[std::size_t(count_++)] : extra_.emplace_back();
    term.seed = index;
    term.t_closest = float(t_closest);
    term.h2 = float(h2);
    term.whole = std::isinf(seed.radius);
    term.inv_r2 = term.whole ? 0.0f : float(1.0 / (seed.radius * seed.radius));
    const glm::dvec3& n = matte_->normal_of(seed);
    term.delta0 = float(glm::dot(oc, n));
    term.delta_rate = float(glm::dot(ray_.dir, n));
}

namespace {

// One seed's factor of B at n samples, max-ed into b[]. Written for GCC's vectoriser (see
// chunk_lanes.h): arrays as __restrict parameters, and flags as 0/1 floats combined by
// multiplication rather than per-lane bools or branches (either makes it give up). Each blend
// x m + y (1 - m) with m in {0, 1} is exact.
// One seed's beta_k and w_k = beta_k cut_k at one sample, for the loops below; inlined into
// them, so each stays one vectorised pass.
struct LaneSeedTerm {
    float beta, w;
};
[[gnu::always_inline]] inline LaneSeedTerm seed_term_at(float t, float v, float t_closest, float h2,
                                                        float inv_r2_used, float delta0, float delta_rate,
                                                        float cut_on, float cut_selective, float lo, float hi,
                                                        float cut_kept, float inv_rcut2) {
    const float dt = t - t_closest;
    const float bj = seed_falloff_sq((dt * dt + h2) * inv_r2_used);
    const float delta = delta0 + delta_rate * t;
    const float kept = seed_falloff_sq(delta * delta * inv_rcut2) * cut_kept;
    const float in_range = (v >= lo ? 1.0f : 0.0f) * (v <= hi ? 1.0f : 0.0f);
    const float cut_here = cut_on * (in_range * cut_selective + (1.0f - cut_selective));
    const float applies = cut_here * (delta < 0.0f ? 1.0f : 0.0f);
    return {bj, bj * (kept * applies + (1.0f - applies))};
}

void seed_weights(const float* __restrict t, const float* __restrict v, int n, float t_closest, float h2,
                  float inv_r2, bool whole, float delta0, float delta_rate, bool cut, bool selective, float lo,
                  float hi, bool cut_zero, float inv_rcut2, float* __restrict b) {
    const float inv_r2_used = whole ? 0.0f : inv_r2;  // beta(0) = 1: r = inf
    const float cut_kept = cut_zero ? 0.0f : 1.0f;     // r_cut = 0 removes the whole front
    const float cut_on = cut ? 1.0f : 0.0f, cut_selective = selective ? 1.0f : 0.0f;
    for (int j = 0; j < n; ++j) {
        const float cut_bj = seed_term_at(t[j], v[j], t_closest, h2, inv_r2_used, delta0, delta_rate, cut_on,
                                          cut_selective, lo, hi, cut_kept, inv_rcut2)
                                 .w;
        b[j] = b[j] > cut_bj ? b[j] : cut_bj;
    }
}

// seed_weights without a cut: the same factor (there the cut's blend is exactly x 1) without
// the cut's falloff, which is half the work of a sample.
void sphere_weights(const float* __restrict t, int n, float t_closest, float h2, float inv_r2, bool whole,
                    float* __restrict b) {
    const float inv_r2_used = whole ? 0.0f : inv_r2;
    for (int j = 0; j < n; ++j) {
        const float dt = t[j] - t_closest;
        const float bj = seed_falloff_sq((dt * dt + h2) * inv_r2_used);
        b[j] = b[j] > bj ? b[j] : bj;
    }
}

// One seed's beta_k and w_k = beta_k cut_k at n samples, stored (seed_weights max-es w_k into B
// instead; the general blend needs each seed's own).
void seed_term_lanes(const float* __restrict t, const float* __restrict v, int n, float t_closest, float h2,
                     float inv_r2, bool whole, float delta0, float delta_rate, bool cut, bool selective, float lo,
                     float hi, bool cut_zero, float inv_rcut2, float* __restrict beta, float* __restrict w) {
    const float inv_r2_used = whole ? 0.0f : inv_r2;
    const float cut_kept = cut_zero ? 0.0f : 1.0f;
    const float cut_on = cut ? 1.0f : 0.0f, cut_selective = selective ? 1.0f : 0.0f;
    for (int j = 0; j < n; ++j) {
        const LaneSeedTerm term = seed_term_at(t[j], v[j], t_closest, h2, inv_r2_used, delta0, delta_rate, cut_on,
                                               cut_selective, lo, hi, cut_kept, inv_rcut2);
        beta[j] = term.beta;
        w[j] = term.w;
    }
}

}  // namespace

void MatteAlongRay::seed_terms(int k, const float* t, const float* v, int n, float* beta, float* w) const {
    const Term& term = this->term(k);
    const Matte& m = *matte_;
    seed_term_lanes(t, v, n, term.t_closest, term.h2, term.inv_r2, term.whole, term.delta0, term.delta_rate, m.cut,
                    m.selective, float(m.cut_lo), float(m.cut_hi), cut_zero_, inv_rcut2_, beta, w);
}

void MatteAlongRay::weights(const float* t, const float* v, int n, float* b) const {
    if (overflow_) {
        for (int j = 0; j < n; ++j) b[j] = weight(t[j], v[j]);
        return;
    }
    for (int j = 0; j < n; ++j) b[j] = 0.0f;
    for (int k = 0; k < count_; ++k) {
        const Term& term = terms_[std::size_t(k)];
        if (!matte_->cut) {
            sphere_weights(t, n, term.t_closest, term.h2, term.inv_r2, term.whole, b);
            continue;
        }
        seed_weights(t, v, n, term.t_closest, term.h2, term.inv_r2, term.whole, term.delta0,
                     term.delta_rate, matte_->cut, matte_->selective, float(matte_->cut_lo), float(matte_->cut_hi),
                     cut_zero_, inv_rcut2_, b);
    }
}

bool ray_sphere_interval(const Ray& ray, glm::dvec3 c, double r, double& t0, double& t1) {
    if (!(r > 0.0)) return false;
    if (std::isinf(r)) {
        t0 = -std::numeric_limits<double>::infinity();
        t1 = std::numeric_limits<double>::infinity();
        return true;
    }
    const glm::dvec3 oc = ray.origin - c;
    const double b = glm::dot(oc, ray.dir);
    const double disc = b * b - (glm::dot(oc, oc) - r * r);
    if (disc <= 0.0) return false;
    const double s = std::sqrt(disc);
    t0 = -b - s;
    t1 = -b + s;
    return true;
}

}  // namespace vs
