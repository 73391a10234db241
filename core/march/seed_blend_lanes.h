// The general blend of a chunk's samples: each seed's own maps and the cut's floor (core/README.md, "Seeds with their own maps").
#pragma once

#include "core/cache/sample_cache.h"
#include "core/march/label_samples.h"
#include "core/march/lane_tables.h"
#include "core/march/ray_march.h"
#include "core/march/render_setup.h"

namespace vs::lanes {

// For n samples (value[], matte parameters t[]) in a ray's seed span, with the global
// classification in (cr, cg, cb, opacity): each seed's beta_k and w_k, B, C and S, the blend with
// the seeds' own maps (pre-integrated, their pairs' equivalent classification of the same
// segments, from `prev`), and gamma(B, C) folded into `opacity`, so the caller composites with
// gamma = 1; B goes to b[] for desaturation. For matte that blends (Matte::blends) only.
// `labels`: the samples' labels, for the matte's label rules.
inline void blend_seed_lanes(const RenderSetup& s, const RayState<float>& st, const float* t, const float* value,
                             float prev, bool preintegrated, int n, float* cr, float* cg, float* cb, float* opacity,
                             float* b, const LabelLanes& labels = {}) {
    constexpr int kMax = int(SampleCache::kChunk);
    alignas(64) float beta[kMax], w[kMax], c[kMax], sum[kMax], own[kMax], a_own[kMax], r_own[kMax], g_own[kMax],
        b_own[kMax];
    alignas(64) float kr[kMax], kg[kMax], kb[kMax], ka[kMax];
    for (int j = 0; j < n; ++j) b[j] = c[j] = sum[j] = own[j] = a_own[j] = r_own[j] = g_own[j] = b_own[j] = 0.0f;
    const MatteAlongRay& along = st.matte;
    const bool label_rules = labels && s.matte.label_rules();
    for (int k = 0; k < along.seed_count(); ++k) {
        along.seed_terms(k, t, value, n, beta, w);
        if (label_rules)
            for (int j = 0; j < n; ++j) s.matte.apply_label_rules(along.seed_index(k), labels.at(j), beta[j], w[j]);
        for (int j = 0; j < n; ++j) {
            b[j] = b[j] > w[j] ? b[j] : w[j];
            const float front = beta[j] - w[j];  // beta_k (1 - cut_k)
            c[j] = c[j] > front ? c[j] : front;
            sum[j] += w[j];
        }
        const SeedClassification* maps = s.seed_maps.of(along.seed_index(k));
        if (!maps) continue;
        if (preintegrated)
            pair_rows(prev, value, maps->pairs, maps->pairs.equivalent, kr, kg, kb, ka, n);
        else
            table_rows(value, maps->table.raw(), maps->table.index_min(), maps->table.index_scale(), kr, kg, kb, ka, n);
        for (int j = 0; j < n; ++j) {
            const float x = w[j] * ka[j];
            own[j] += w[j];
            a_own[j] += x;
            r_own[j] += x * kr[j];
            g_own[j] += x * kg[j];
            b_own[j] += x * kb[j];
        }
    }
    const Matte& m = s.matte;
    for (int j = 0; j < n; ++j) {
        const glm::vec4 e = blend_seed_maps(glm::vec4(cr[j], cg[j], cb[j], opacity[j]), b[j], sum[j], own[j], a_own[j],
                                            glm::vec3(r_own[j], g_own[j], b_own[j]));
        cr[j] = e.x;
        cg[j] = e.y;
        cb[j] = e.z;
        opacity[j] = m.gamma(b[j], c[j]) * e.w;
    }
}

}  // namespace vs::lanes
