// A whole chunk inside a ray's seed span composited in one pass: matte, classification, opacity correction and scan in registers.
#pragma once

#include "core/cache/chunk_pool.h"
#include "core/cache/sample_cache.h"
#include "core/march/composite_tables.h"
#include "core/march/lane_shades.h"
#include "core/march/ray_march.h"
#include "core/march/render_setup.h"

namespace vs {

#if defined(__AVX2__) && defined(__FMA__)
// Whether a frame's seed-span chunks can take seed_span_chunk_composite: chunks_in_one_pass, a
// matte with no blend (no seed's own maps,
// no cut that removes, no label rules; the paper's cut-away is B's), and an opacity correction
// by a closed law (the table law needs pow() for nearly opaque samples).
bool seed_span_in_one_pass(const RenderSetup& s, const CompositeTables& tables);

// What general_lanes and ChunkLanes::composite make of a whole chunk of 16-bit samples that
// lies inside the ray's seed span and away from its end segments (samples [k0, k0 + kChunk),
// k0 > 0, the last sample of the ray behind them), without labels, in a frame where
// seed_span_in_one_pass holds, on a ray whose matte has a form on eight lanes
// (MatteAlongRay::weights_in_lanes). Eight samples at a time are dequantised, shaded, given B at
// their midpoints, classified, scaled by gamma (and desaturated), corrected and composited in
// registers, where the two passes write and read a dozen arrays between five calls: the same
// arithmetic in the same order, so the same bits (tests/march/seed_span_chunk_test.cpp).
ChunkComposite seed_span_chunk_composite(const SampleCache& cache, const CachedSample16* samples,
                                         const RenderSetup& s, const RayState<float>& st,
                                         const CompositeTables& tables, const lanes::EntryShades& shades,
                                         int k0);
#endif

}  // namespace vs
