// Fresh samples of one ray a chunk at a time: positions, the lane fetch and the lane shader.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "core/march/gradient_volume.h"
#include "core/march/label_samples.h"
#include "core/march/normal_code.h"
#include "core/march/ray_march.h"
#include "core/march/render_setup.h"

namespace vs {

// Samples [k0, k0 + n) of a ray (n <= kLanes): the value and shade S of each, at the same
// positions march_reference uses, fetched with GradientVolume::sample_lanes and shaded through
// the frame's ShadeTable from their normal codes (or, without a table, Shader::shade_lanes).
// Shared by the cache fill, the cached walks (which store the codes and shade them here) and
// the uncached fresh path, so all see the same samples and the same shades.
class RaySampler {
public:
    static constexpr int kLanes = GradientVolume::kLanes;

    RaySampler(const RenderSetup& s, const GradientVolume& grad, const Ray& ray, const RayState<float>& st)
        : s_(s), grad_(grad), st_(st), inv_spacing_(1.0 / s.spacing), offset_(s.voxel_offset), eye_(-st.dir),
          depth_(s, ray) {}

    // Voxel-space positions (of this volume's voxels: a part's are offset from the whole
    // grid's) and depth-cue distances of samples [k0, k0 + n).
    void positions(int k0, int n, float* qx, float* qy, float* qz, float* d) const {
        // The offset in a local: read through the setup, it could alias the outputs, and the
        // loop would reload it every lane instead of vectorising (the cache fill, which finds
        // the positions of every chunk it enters, took 1.4x as long).
        const glm::vec3 offset = offset_;
        for (int j = 0; j < n; ++j) {
            const float t = st_.midpoint(k0 + j);
            const glm::vec3 q = (st_.origin + st_.dir * t) * inv_spacing_ - offset;
            qx[j] = q.x;
            qy[j] = q.y;
            qz[j] = q.z;
            d[j] = depth_.at(t);
        }
    }
    // Value and normal code at n positions from positions().
    void sample_codes(const float* qx, const float* qy, const float* qz, int n, float* value,
                      std::uint16_t* code) const {
        alignas(64) float gx[kLanes], gy[kLanes], gz[kLanes];
        grad_.sample_lanes(qx, qy, qz, n, value, gx, gy, gz);
        normal_code::encode(gx, gy, gz, float(s_.shader.min_gradient), n, code);
    }
    // The ray's state and its depth-cue line (zero without the cue).
    const RayState<float>& state() const { return st_; }
    const DepthAlongRay<float>& depth() const { return depth_; }
    // The shades of samples [k0, k0 + n) from their normal codes (the frame's table must be set).
    void shade_codes(int k0, const std::uint16_t* code, int n, float* shade) const {
        alignas(64) float d[kLanes];
        if (s_.shader.depth_cue)
            for (int j = 0; j < n; ++j) d[j] = depth_.at(st_.midpoint(k0 + j));
        s_.shade_table->shade(code, d, eye_, n, shade);
    }
    // Value and shade at n positions from positions().
    void sample_at(const float* qx, const float* qy, const float* qz, const float* d, int n, float* value,
                   float* shade) const {
        if (s_.shade_table) {
            alignas(64) std::uint16_t code[kLanes];
            sample_codes(qx, qy, qz, n, value, code);
            s_.shade_table->shade(code, d, eye_, n, shade);
            return;
        }
        alignas(64) float gx[kLanes], gy[kLanes], gz[kLanes];
        grad_.sample_lanes(qx, qy, qz, n, value, gx, gy, gz);
        s_.shader.shade_lanes(gx, gy, gz, d, eye_, shade, n);
    }
    // `labels` (when the frame draws a label map, else untouched): the samples' labels.
    void sample(int k0, int n, float* value, float* shade, LabelMixes* labels = nullptr) const {
        alignas(64) float qx[kLanes], qy[kLanes], qz[kLanes], d[kLanes];
        positions(k0, n, qx, qy, qz, d);
        sample_at(qx, qy, qz, d, n, value, shade);
        if (labels) labels_at(qx, qy, qz, n, *labels);
    }
    // The labels at n positions from positions(), when the frame draws a label map.
    void labels_at(const float* qx, const float* qy, const float* qz, int n, LabelMixes& out) const {
        if (s_.labels) label_mixes(*s_.labels->map, qx, qy, qz, n, out);
    }
    // What the cache keeps of the labels at n positions (the frame must draw a label map).
    void label_codes_at(const float* qx, const float* qy, const float* qz, int n, ChunkLabels& out) const {
        LabelMixes mixes;
        label_mixes(*s_.labels->map, qx, qy, qz, n, mixes);
        encode_label_mixes(mixes, n, out);
    }
    // The labels of cached samples [k0, k0 + n) from what the cache kept (the frame must draw a
    // label map).
    void expand_labels(int k0, int n, const ChunkLabels& codes, LabelMixes& out) const {
        decode_label_mixes(*s_.labels->map, codes, n, [&](float* qx, float* qy, float* qz) {
            alignas(64) float d[kLanes];
            positions(k0, n, qx, qy, qz, d);
        }, out);
    }

private:
    const RenderSetup& s_;
    const GradientVolume& grad_;
    const RayState<float>& st_;
    glm::vec3 inv_spacing_, offset_, eye_;
    DepthAlongRay<float> depth_;
};

}  // namespace vs
