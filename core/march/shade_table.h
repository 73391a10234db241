// The shade of every normal code for one lighting and view: cached samples are shaded by a lookup, so a lighting edit re-composites.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/march/normal_code.h"
#include "core/march/shading.h"
#include "core/view/camera.h"

namespace vs {

// What the table's entries depend on: the Phong coefficients, the light and the view direction
// E (grid space), and whether the highlight is left out of it (perspective). Not the depth cue,
// applied per sample, nor min_gradient, which decides the codes themselves.
struct ShadeTableKey {
    double ka = 0, kd = 0, ks = 0, m = 0;
    bool two_sided = false;
    glm::dvec3 light{0.0}, eye{0.0};
    bool per_ray_specular = false;
    bool operator==(const ShadeTableKey&) const = default;
};

// S = table[code] / (d + k) (core/README.md, Shading). Orthographic rays share E, so an entry
// is ka + kd N.L + ks (H.N)^m for the code's normal N. Perspective rays each have their own E
// (up to 30 degrees apart at the corners of a 40-degree view), and a highlight taken for the
// central one would be off by up to a tenth of ks there, so the entries then hold ka + kd N.L
// only, and shade() adds each ray's highlight from the decoded normal and that ray's H.
class ShadeTable {
public:
    // Makes the table right for `shader` and `camera` (grid space): rebuilt only when the key
    // changes (a lighting edit, a new view direction), else only the depth cue is taken over.
    void prepare(const Shader& shader, const Camera& camera);

    // S of n samples of one ray from their normal codes; `eye` is the ray's E (read only for
    // a per-ray highlight), `depth` the samples' depth-cue distances (read only with the depth
    // cue on).
    void shade(const std::uint16_t* __restrict code, const float* __restrict depth, const glm::vec3& eye, int n,
               float* __restrict out) const;

    bool depth_cue() const { return shader_.depth_cue; }
    // Whether S is the entry, divided by the depth cue where that is on (no per-ray highlight),
    // and the entries by code and the cue's k, for kernels that shade in registers
    // (lanes::EntryShades).
    bool entry_per_code() const { return !key_->per_ray_specular; }
    const float* entries() const { return entries_.data(); }
    float cue_k() const { return float(shader_.k); }
    const std::optional<ShadeTableKey>& key() const { return key_; }

private:
    void build(const ShadeTableKey& key);

    std::optional<ShadeTableKey> key_;
    Shader shader_{};
    std::vector<float> entries_;  // normal_code::kCodes, kNone = ka
};

}  // namespace vs
