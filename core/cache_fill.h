// Sampling one ray into the sample cache, chunk by chunk: the inner loop of a cache fill.
#pragma once

#include <algorithm>

#include <glm/vec3.hpp>

#include "core/gradient_volume.h"
#include "core/ray_march.h"
#include "core/render_setup.h"
#include "core/sample_cache.h"

namespace vs {

// Samples every sample of the ray (no early termination and no skipping, so that a later
// opacity edit can reveal anything) and stores value and shade at `offset`. Per chunk of
// SampleCache::kChunk samples, positions and trilinear fetches go sample by sample, then the
// shading and the quantisation run as loops over the chunk's lanes (which vectorise) and the
// chunk's value range is widened once. The same positions, fetches and shader as march_fresh,
// which did all of it per sample with a branching scalar shader and updated the chunk record
// after every sample.
inline void fill_ray(const RenderSetup& s, const GradientVolume& grad, const Ray& ray, const RayGeometry& g,
                     SampleCache& cache, std::uint64_t offset) {
    constexpr std::uint32_t kChunk = SampleCache::kChunk;
    static_assert(int(kChunk) <= GradientVolume::kLanes, "a chunk is fetched in one call");
    const RayState<float> st = begin_ray<float>(s, ray, g);
    const glm::vec3 inv_spacing(1.0 / s.spacing);
    const glm::vec3 eye = -st.dir;
    const DepthAlongRay<float> depth(s, ray);
    for (std::uint32_t c0 = 0; c0 < g.n; c0 += kChunk) {
        const int n = int(std::min(kChunk, g.n - c0));
        alignas(64) float qx[kChunk], qy[kChunk], qz[kChunk], d[kChunk];
        for (int j = 0; j < n; ++j) {
            const float t = st.midpoint(int(c0) + j);
            const glm::vec3 q = (st.origin + st.dir * t) * inv_spacing;
            qx[j] = q.x;
            qy[j] = q.y;
            qz[j] = q.z;
            d[j] = depth.at(t);
        }
        alignas(64) float value[kChunk], gx[kChunk], gy[kChunk], gz[kChunk], shade[kChunk];
        grad.sample_lanes(qx, qy, qz, n, value, gx, gy, gz);
        s.shader.shade_lanes(gx, gy, gz, d, eye, shade, n);
        cache.store_chunk(offset + c0, value, shade, n);
    }
}

}  // namespace vs
