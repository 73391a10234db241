// Per-ray work shared by every render path: fresh sampling and front-to-back compositing.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/march/gradient_volume.h"
#include "core/march/label_samples.h"
#include "core/march/render_setup.h"
#include "core/march/skip_grid.h"
#include "core/view/ray_geometry.h"

namespace vs {

// The running state of one ray being composited.
template <class T>
struct RayState {
    using V3 = glm::vec<3, T>;
    V3 origin, dir;                // the ray: origin + t dir, unit dir
    T t_in, t_out, t_grid, step;   // see RayGeometry; step in world units
    T inv_dt0;
    bool lead = false, open_back = false;  // see RayGeometry: a part's run of the ray
    int seed_lo = 0, seed_hi = 0;  // samples [seed_lo, seed_hi) may have B > 0
    int maps_lo = 0, maps_hi = 0;  // samples [maps_lo, maps_hi) may see a seed's own maps
    MatteAlongRay matte;           // B there, for the float paths
    V3 colour{T(0)};
    T trans = T(1);

    // Whether samples [first, end) reach the seed span, where the matte must be evaluated.
    bool touches_seeds(int first, int end) const { return first < seed_hi && end > seed_lo; }
    // Whether samples [first, end) reach where some seed's own maps apply.
    bool touches_seed_maps(int first, int end) const { return first < maps_hi && end > maps_lo; }

    // Sample i's segment: its midpoint parameter and its length.
    T segment_start(int i) const { return std::max(t_in, t_grid + step * T(i)); }
    T segment_end(int i) const { return std::min(t_out, t_grid + step * T(i + 1)); }
    T midpoint(int i) const { return T(0.5) * (segment_start(i) + segment_end(i)); }
    T exponent(int i) const {
        if (lead && i == 0) return T(0);
        return std::max(segment_end(i) - segment_start(i), T(0)) * inv_dt0;
    }
    V3 position(int i) const { return origin + dir * midpoint(i); }
    // Pre-integrated, sample i's segment runs from the sample before (the ray's entry for the
    // first) to sample i (the ray's exit for the last, `last`): the same total length as the
    // plain segments, with no half segment lost at either end.
    T preintegrated_exponent(int i, int last) const {
        if (lead && i == 0) return T(0);
        const T start = i == 0 ? t_in : midpoint(i - 1), end = i == last && !open_back ? t_out : midpoint(i);
        return std::max(end - start, T(0)) * inv_dt0;
    }
};

template <class T>
RayState<T> begin_ray(const RenderSetup& s, const Ray& ray, const RayGeometry& g) {
    RayState<T> st;
    st.origin = glm::vec<3, T>(ray.origin);
    st.dir = glm::vec<3, T>(ray.dir);
    st.t_in = T(g.t_in);
    st.t_out = T(g.t_out);
    st.t_grid = T(g.t_grid);
    st.step = T(s.step);
    st.inv_dt0 = T(1.0 / s.voxel_step);
    st.lead = g.lead;
    st.open_back = g.open_back;
    if (s.matte.active) {
        // Only inside some seed's sphere can B be non-zero; elsewhere gamma = mn exactly.
        // Each seed's support is clipped to the ray's extent first (one step of margin, the
        // same test the overlay mask makes), so a seed that misses this ray's part of the box
        // cannot stretch the span of another: a seed the overlay does not revisit leaves the
        // span, and so every sample's path, as it was.
        const double near = double(g.t_in) - s.step, far = double(g.t_out) + s.step;
        if constexpr (std::is_same_v<T, float>) st.matte.reset(s.matte, ray);
        const double inf = std::numeric_limits<double>::infinity();
        double lo = inf, hi = -inf, maps_lo = inf, maps_hi = -inf;
        for (std::size_t k = 0; k < s.matte.seeds.size(); ++k) {
            const Seed& seed = s.matte.seeds[k];
            double a, b;
            if (!s.matte.support(ray, seed, a, b) || b < near || a > far) continue;
            if constexpr (std::is_same_v<T, float>) st.matte.add(seed, int(k));
            lo = std::min(lo, std::max(a, near));
            hi = std::max(hi, std::min(b, far));
            if (s.seed_maps.of(int(k))) {
                maps_lo = std::min(maps_lo, std::max(a, near));
                maps_hi = std::max(maps_hi, std::min(b, far));
            }
        }
        // Sample indices of a parameter interval, one sample of margin each side.
        auto samples_of = [&](double t0, double t1, int& first, int& end) {
            if (!(t1 > t0)) return;
            first = int(std::clamp(std::floor((t0 - g.t_grid) / s.step) - 1.0, 0.0, double(g.n)));
            end = int(std::clamp(std::ceil((t1 - g.t_grid) / s.step) + 1.0, 0.0, double(g.n)));
        };
        samples_of(lo, hi, st.seed_lo, st.seed_hi);
        samples_of(maps_lo, maps_hi, st.maps_lo, st.maps_hi);
    }
    return st;
}

// 1 - (1 - a)^e for the interior exponent e = step / dt0: the opacity correction of every
// full-length segment in a seed span. The common steps have exact closed forms (e = 1: a;
// e = 1/2: 1 - sqrt(1 - a); e = 1/4: the square root twice), which vectorise to a few
// instructions; other steps use a table, linear interpolation being within 1e-6 up to
// a = 0.98, past which the curve steepens (for e < 1 its slope is unbounded at a = 1) and
// callers use pow().
class AlphaCorrection {
public:
    enum class Law { identity, square_root, fourth_root, table };
    static constexpr int kSize = 4096;
    static constexpr float kLimit = 0.98f;
    explicit AlphaCorrection(double exponent) : exponent_(float(exponent)) {
        law_ = exponent == 1.0 ? Law::identity
             : exponent == 0.5 ? Law::square_root
             : exponent == 0.25 ? Law::fourth_root
                                : Law::table;
        for (int i = 0; i <= kSize; ++i)
            v_[std::size_t(i)] = 1.0f - float(std::pow(1.0 - double(kLimit) * i / kSize, exponent));
    }
    Law law() const { return law_; }
    float exponent() const { return exponent_; }
    // The correction of one opacity a in [0, 1), exactly (the table law by pow()).
    float corrected(float a) const {
        switch (law_) {
        case Law::identity: return a;
        case Law::square_root: return 1.0f - std::sqrt(1.0f - a);
        case Law::fourth_root: return 1.0f - std::sqrt(std::sqrt(1.0f - a));
        default: return 1.0f - std::pow(1.0f - a, exponent_);
        }
    }
    const float* table() const { return v_.data(); }

private:
    float exponent_;
    Law law_;
    std::array<float, kSize + 1> v_;
};

// Adds sample i with data value `value`, shade S and classification (rgb, opacity per dt0):
// the reference path, one sample at a time (the float paths use chunk_lanes.h).
// The matte's B and gamma at sample i, and the classification the seeds' own maps blend
// `cls` into (core/README.md, "Seeds with their own maps"), exactly.
// `labels`: the sample's labels, for the matte's label rules (null: none drawn).
template <class T>
glm::vec<4, T> matte_sample(const RenderSetup& s, const RayState<T>& st, int i, T value, const glm::vec<4, T>& cls,
                            T& b, T& gamma, const LabelMix* labels = nullptr) {
    const Matte& m = s.matte;
    b = T(0);
    if (!(i >= st.seed_lo && i < st.seed_hi)) {
        gamma = m.gamma(T(0));
        return cls;
    }
    if (!m.blends()) {
        b = T(m.weight(st.position(i), value));
        gamma = m.gamma(b);
        return cls;
    }
    const glm::vec<3, T> p = st.position(i);
    T c = T(0), sum = T(0), own = T(0), a_own = T(0);
    glm::vec<3, T> ac_own(T(0));
    for (std::size_t k = 0; k < m.seeds.size(); ++k) {
        auto w = m.seed_weight(m.seeds[k], p, value);
        if (labels) m.apply_label_rules(int(k), *labels, w.beta, w.w);
        b = std::max(b, w.w);
        c = std::max(c, w.beta - w.w);
        sum += w.w;
        const SeedClassification* maps = s.seed_maps.of(int(k));
        if (!maps || !(w.w > T(0))) continue;
        const T ak = T(maps->opacity(double(value)));
        own += w.w;
        a_own += w.w * ak;
        ac_own += glm::vec<3, T>(maps->colour(double(value))) * (w.w * ak);
    }
    gamma = m.gamma(b, c);
    return blend_seed_maps(cls, b, sum, own, a_own, ac_own);
}

// `labels`: the sample's labels where the setup draws a label map (else null).
template <class T>
inline void composite_sample(const RenderSetup& s, RayState<T>& st, int i, T value, T shade,
                             const glm::vec<4, T>& global, const LabelMix* labels = nullptr) {
    // gamma * 0 = 0: nothing the matte can do, unless a seed's own map lends opacity.
    if (!(global.w > T(0)) && !(s.matte.active && s.matte.seed_maps)) return;
    T b = T(0), gamma = T(1);
    glm::vec<4, T> cls = global;
    if (s.matte.active) cls = matte_sample(s, st, i, value, global, b, gamma, s.labels ? labels : nullptr);
    if (s.labels && labels) {
        glm::vec<3, T> rgb(cls);
        apply_label_mix(s.labels->look, labels->first, labels->second, labels->share, rgb, cls.w);
        cls = glm::vec<4, T>(rgb, cls.w);
    }
    const T a = std::clamp(gamma * cls.w, T(0), T(1));
    if (!(a > T(0))) return;
    // A segment of no length adds nothing, however opaque (a part's lead sample).
    const T e = st.exponent(i);
    const T alpha = !(e > T(0)) ? T(0) : a >= T(1) ? T(1) : T(1) - std::pow(T(1) - a, e);
    glm::vec<3, T> rgb(cls);
    if (s.matte.active && s.matte.desaturate) {
        const T luma = T(0.2126) * rgb.x + T(0.7152) * rgb.y + T(0.0722) * rgb.z;
        rgb = glm::vec<3, T>(luma) + (rgb - glm::vec<3, T>(luma)) * b;
    }
    st.colour += rgb * (st.trans * alpha * shade);
    st.trans *= T(1) - alpha;
}

// The pixel: the composite over the setup's background, and the transmittance left (which a
// part's partial image keeps; its background is none).
template <class T>
glm::vec4 finish_ray(const RenderSetup& s, const RayState<T>& st) {
    return glm::vec4(glm::vec3(st.colour + glm::vec<3, T>(s.background) * st.trans), float(st.trans));
}

// The first sample index after i whose midpoint lies past where the ray leaves block b.
template <class T>
std::uint32_t sample_after_block(const RayState<T>& st, const SkipGrid& grid, glm::ivec3 b, std::uint32_t i) {
    const glm::dvec3 lo = grid.block_lo(b), hi = grid.block_hi(b);
    double t_exit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (st.dir[a] == T(0)) continue;
        const double bound = st.dir[a] > T(0) ? hi[a] : lo[a];
        t_exit = std::min(t_exit, (bound - double(st.origin[a])) / double(st.dir[a]));
    }
    const double next = std::ceil((t_exit - double(st.t_grid)) / double(st.step) - 0.5);
    return std::uint32_t(std::max(double(i) + 1.0, std::min(next, 4.0e9)));
}

// The depth-cue distance d along a ray; d(p) is affine along it: d(origin) + t (dir . f) / 2R.
// Only the depth cue reads d, so without it the line is not worked out (d = 0): every ray of
// every path makes one.
template <class T>
struct DepthAlongRay {
    T d0 = T(0), rate = T(0);
    DepthAlongRay(const RenderSetup& s, const Ray& ray) {
        if (!s.shader.depth_cue) return;
        const double r = s.box.bounding_radius();
        d0 = T(s.depth(ray.origin));
        rate = r > 0 ? T(glm::dot(ray.dir, s.camera.forward()) / (2.0 * r)) : T(0);
    }
    T at(T t) const { return d0 + rate * t; }
};

// Samples one ray fresh and composites it sample by sample, every sample to the ray's end:
// trilinear value and gradient, shading, classification through `classify(value) -> vec4`.
// The reference mode's path (T = double, the exact maps); the float paths go a chunk at a time
// (fresh_march.h, cache_fill.h).
template <class T, class Classify>
glm::vec4 march_reference(const RenderSetup& s, const GradientVolume& grad, const Ray& ray,
                          const RayGeometry& g, const Classify& classify) {
    using V3 = glm::vec<3, T>;
    RayState<T> st = begin_ray<T>(s, ray, g);
    const V3 inv_spacing = V3(1.0 / s.spacing);
    const V3 eye = -st.dir;
    const DepthAlongRay<T> depth(s, ray);
    for (std::uint32_t i = 0; i < g.n; ++i) {
        const T t = st.midpoint(int(i));
        const V3 q = (st.origin + st.dir * t) * inv_spacing - V3(s.voxel_offset);
        const glm::vec<4, T> vg = grad.sample<T>(q);
        const T shade = s.shader.shade(V3(vg.y, vg.z, vg.w), eye, depth.at(t));
        LabelMix labels;
        if (s.labels) labels = label_mix_at<T>(*s.labels->map, q);
        composite_sample(s, st, int(i), vg.x, shade, glm::vec<4, T>(classify(vg.x)), s.labels ? &labels : nullptr);
    }
    return finish_ray(s, st);
}

}  // namespace vs
