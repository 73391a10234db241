// Sampling and compositing one ray fresh, a chunk at a time: the float path of renders that do not read the cache.
#pragma once

#include <algorithm>

#include "core/march/chunk_lanes.h"
#include "core/march/ray_sampler.h"
#include "core/march/skip_grid.h"

namespace vs {

// Fresh samples of the ray in chunks of RaySampler::kLanes, composited with the same lanes as
// cached samples (general_lanes: matte, gamma, desaturation, opacity correction), so a fresh
// pixel differs from a cached one only by the cache's quantisation. Before each chunk, blocks
// of `skip` that classify transparent are jumped over; the ray stops once its transmittance is
// below `ert`, checked after each chunk (a chunk's samples past that point are still
// composited: a little more accurate, never less). `taken` counts the samples taken.
// Pre-integrated, each sample's segment starts at the value before it, carried across chunks;
// a block is skipped only when the values from that one through the block's range are all
// transparent, and the value before the sample after the block is taken alone (so the segment
// that leaves a skipped block knows where it starts).
inline glm::vec3 march_fresh_lanes(const RenderSetup& s, const GradientVolume& grad, const Ray& ray,
                                   const RayGeometry& g, const CompositeTables& tables, float ert,
                                   const SkipGrid* skip, std::uint32_t& taken) {
    constexpr int kLanes = RaySampler::kLanes;
    static_assert(kLanes <= ChunkLanes::kMax, "general_lanes takes a whole sampled chunk");
    RayState<float> st = begin_ray<float>(s, ray, g);
    const RaySampler sampler(s, grad, ray, st);
    const glm::vec3 inv_spacing(1.0 / s.spacing);
    const int last = int(g.n) - 1;
    ChunkLanes lanes;
    // The running composite in a local (general_lanes reads `st` by reference).
    ChunkComposite acc{st.colour, st.trans};
    const bool pre = tables.preintegrated;
    float prev = 0.0f, prev_shade = 0.0f;  // pre-integrated: sample i - 1's, once i > 0
    for (std::uint32_t i = 0; i < g.n && acc.trans >= ert;) {
        if (skip) {
            const glm::ivec3 b = skip->block_of((st.origin + st.dir * st.midpoint(int(i))) * inv_spacing);
            bool skippable = skip->transparent(b);
            if (skippable && pre) {
                float lo, hi;
                skip->range(b, lo, hi);
                if (i > 0) lo = std::min(lo, prev), hi = std::max(hi, prev);
                skippable = tables.transparent_between(s.table, lo, hi);
            }
            if (skippable) {
                i = sample_after_block(st, *skip, b, i);
                if (pre && i < g.n) {
                    sampler.sample(int(i) - 1, 1, &prev, &prev_shade);
                    ++taken;
                }
                continue;
            }
        }
        const int n = int(std::min<std::uint32_t>(kLanes, g.n - i));
        alignas(64) float value[kLanes], shade[kLanes];
        sampler.sample(int(i), n, value, shade);
        const bool in_seed_span = int(i) < st.seed_hi && int(i) + n > st.seed_lo;
        // The first sample's segment has no front: it classifies as its own value alone.
        general_lanes(s, st, value, shade, int(i), n, tables, last, in_seed_span, i > 0 ? prev : value[0],
                      i > 0 ? prev_shade : shade[0], lanes);
        acc.apply(lanes.composite());
        prev = value[n - 1];
        prev_shade = shade[n - 1];
        taken += std::uint32_t(n);
        i += std::uint32_t(n);
    }
    st.colour = acc.colour;
    st.trans = acc.trans;
    return finish_ray(s, st);
}

}  // namespace vs
