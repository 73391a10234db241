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
// transparent, and the chunk after a skipped block starts one sample early, so the segment
// that leaves the block knows where it starts.
inline glm::vec4 march_fresh_lanes(const RenderSetup& s, const GradientVolume& grad, const Ray& ray,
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
    // Pre-integrated, after a skipped block sample i - 1 (inside that block, so its value lies
    // in [pending_lo, pending_hi]) is taken only when the next chunk is sampled: rays crossing
    // long runs of transparent blocks take no sample per block.
    bool front_pending = false;
    float pending_lo = 0.0f, pending_hi = 0.0f;
    for (std::uint32_t i = 0; i < g.n && acc.trans >= ert;) {
        if (skip) {
            const glm::ivec3 b =
                skip->block_of((st.origin + st.dir * st.midpoint(int(i))) * inv_spacing - s.voxel_offset);
            bool skippable = skip->transparent(b);
            float lo = 0.0f, hi = 0.0f;
            // A block the global maps hide may still show through a seed's own maps where the
            // samples it would skip reach them.
            const bool maps_here = skippable && st.maps_hi > st.maps_lo &&
                                   st.touches_seed_maps(int(i), int(sample_after_block(st, *skip, b, i)));
            if (skippable && (pre || maps_here)) {
                skip->range(b, lo, hi);
                if (pre) {
                    if (front_pending) lo = std::min(lo, pending_lo), hi = std::max(hi, pending_hi);
                    else if (i > 0) lo = std::min(lo, prev), hi = std::max(hi, prev);
                }
                skippable = tables.transparent_between(visibility_table(s, maps_here), lo, hi);
            }
            if (skippable) {
                i = sample_after_block(st, *skip, b, i);
                if (pre) {
                    skip->range(b, pending_lo, pending_hi);
                    front_pending = true;
                }
                continue;
            }
        }
        alignas(64) float value[kLanes], shade[kLanes];
        LabelMixes labels;
        LabelMixes* const labels_out = s.labels ? &labels : nullptr;
        LabelLanes label_lanes = s.labels ? LabelLanes(labels) : LabelLanes();
        const float* v = value;
        const float* sh = shade;
        int n = int(std::min<std::uint32_t>(kLanes, g.n - i));
        if (front_pending) {
            // One chunk from sample i - 1: its first lane is the front of sample i's segment.
            n = int(std::min<std::uint32_t>(kLanes, g.n - i + 1));
            sampler.sample(int(i) - 1, n, value, shade, labels_out);
            prev = value[0];
            prev_shade = shade[0];
            ++v, ++sh, --n, ++taken;
            label_lanes = label_lanes.from(1);
            front_pending = false;
        } else {
            sampler.sample(int(i), n, value, shade, labels_out);
        }
        const bool in_seed_span = st.touches_seeds(int(i), int(i) + n);
        // The first sample's segment has no front: it classifies as its own value alone.
        general_lanes(s, st, v, sh, int(i), n, tables, last, in_seed_span, i > 0 ? prev : v[0], i > 0 ? prev_shade : sh[0],
                      lanes, label_lanes);
        acc.apply(lanes.composite());
        prev = v[n - 1];
        prev_shade = sh[n - 1];
        taken += std::uint32_t(n);
        i += std::uint32_t(n);
    }
    st.colour = acc.colour;
    st.trans = acc.trans;
    return finish_ray(s, st);
}

}  // namespace vs
