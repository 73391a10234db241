// Per-edit lookup table for interior cache samples, so a re-composite does no pow() there.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "core/cache/cache_keys.h"
#include "core/march/preintegration.h"
#include "core/march/ray_march.h"
#include "core/march/render_setup.h"

namespace vs {

// For a full interior segment with B = 0, on the classification table's grid of
// ClassificationTable::kSize values over the range: (rgb' * alpha, alpha), alpha already
// corrected for the segment length and gamma = mn (or 1), rgb' desaturated where the matte says
// so. It depends on the maps, the matte's mn and toggles and the step, never on seeds, so one
// table serves a run of overlays; at 4096 entries (64 KB) it stays in the core's cache, where a
// table per 16-bit value (1 MB) missed on nearly every sample.
struct CompositeTables {
    std::optional<CompositeTablesKey> key;  // none until first built
    std::unique_ptr<AlphaCorrection> interior_alpha;  // for seed-span samples of full length
    std::vector<glm::vec4> interior;
    float min = 0.0f, scale = 0.0f;  // value -> continuous table index
    // What each interior entry was made with (interior_entry, with interior_alpha's
    // correction): gamma = mn (or 1) and desaturation, for samples whose entry is made on its
    // own (labels).
    float gamma0 = 1.0f;
    bool grey = false;
    // With sampling.preintegrated, segments classify by their (front, back) values instead.
    bool preintegrated = false;
    PreintegrationTable pairs;  // built only when preintegrated

    // Whether every segment whose front and back values lie in [lo, hi] adds nothing: the
    // classification is transparent there, widened, when pre-integrated, by one table node
    // each side (a bilinear read mixes in the neighbouring nodes' intervals).
    bool transparent_between(const ClassificationTable& table, float lo, float hi) const {
        if (!preintegrated) return table.transparent_between(lo, hi);
        return table.transparent_between(lo - pairs.node_span, hi + pairs.node_span);
    }

    glm::vec4 lookup(float value) const {
        float x = (value - min) * scale;
        x = x < 0.0f ? 0.0f : (x > float(ClassificationTable::kSize - 1) ? float(ClassificationTable::kSize - 1) : x);
        const int i = int(x);
        const int j = i + 1 < ClassificationTable::kSize ? i + 1 : i;
        return interior[i] + (interior[j] - interior[i]) * (x - float(i));
    }
};

// The key under which the tables can be reused: the composite, the step, the value range and
// whether segments are pre-integrated.
CompositeTablesKey composite_tables_key(const RenderSetup& setup, const CompositeKey& composite);

void build_composite_tables(const RenderSetup& setup, CompositeTables& tables);

}  // namespace vs
