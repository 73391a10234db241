// Fresh samples of one ray a chunk at a time: positions, the lane fetch and the lane shader.
#pragma once

#include <glm/vec3.hpp>

#include "core/march/gradient_volume.h"
#include "core/march/ray_march.h"
#include "core/march/render_setup.h"

namespace vs {

// Samples [k0, k0 + n) of a ray (n <= kLanes): the value and shade S of each, at the same
// positions march_reference uses, fetched with GradientVolume::sample_lanes and shaded with
// Shader::shade_lanes. Shared by the cache fill and the uncached fresh path, so both see the
// same samples.
class RaySampler {
public:
    static constexpr int kLanes = GradientVolume::kLanes;

    RaySampler(const RenderSetup& s, const GradientVolume& grad, const Ray& ray, const RayState<float>& st)
        : s_(s), grad_(grad), st_(st), inv_spacing_(1.0 / s.spacing), eye_(-st.dir), depth_(s, ray) {}

    // Voxel-space positions (of this volume's voxels: a part's are offset from the whole
    // grid's) and depth-cue distances of samples [k0, k0 + n).
    void positions(int k0, int n, float* qx, float* qy, float* qz, float* d) const {
        for (int j = 0; j < n; ++j) {
            const float t = st_.midpoint(k0 + j);
            const glm::vec3 q = (st_.origin + st_.dir * t) * inv_spacing_ - s_.voxel_offset;
            qx[j] = q.x;
            qy[j] = q.y;
            qz[j] = q.z;
            d[j] = depth_.at(t);
        }
    }
    // Value and shade at n positions from positions().
    void sample_at(const float* qx, const float* qy, const float* qz, const float* d, int n, float* value,
                   float* shade) const {
        alignas(64) float gx[kLanes], gy[kLanes], gz[kLanes];
        grad_.sample_lanes(qx, qy, qz, n, value, gx, gy, gz);
        s_.shader.shade_lanes(gx, gy, gz, d, eye_, shade, n);
    }
    void sample(int k0, int n, float* value, float* shade) const {
        alignas(64) float qx[kLanes], qy[kLanes], qz[kLanes], d[kLanes];
        positions(k0, n, qx, qy, qz, d);
        sample_at(qx, qy, qz, d, n, value, shade);
    }

private:
    const RenderSetup& s_;
    const GradientVolume& grad_;
    const RayState<float>& st_;
    glm::vec3 inv_spacing_, eye_;
    DepthAlongRay<float> depth_;
};

}  // namespace vs
