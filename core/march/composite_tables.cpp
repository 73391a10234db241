// Building the interior table: length-corrected opacity and premultiplied colour per table value.
#include "composite_tables.h"

#include <cmath>

namespace vs {

CompositeTablesKey composite_tables_key(const RenderSetup& s, const CompositeKey& composite) {
    return {composite, s.step, s.voxel_step, s.volume->range()};
}

void build_composite_tables(const RenderSetup& s, CompositeTables& t) {
    constexpr int n = ClassificationTable::kSize;
    const ValueRange range = s.volume->range();
    t.interior.resize(n);
    t.min = range.min;
    t.scale = range.span() > 0 ? float((n - 1) / double(range.span())) : 0.0f;
    const Matte& m = s.matte;
    const float gamma0 = m.active ? float(m.gamma(0.0)) : 1.0f;
    const bool grey = m.active && m.desaturate;
    // A full interior segment is exactly one step long: dt_i / dt0 = step / dt0.
    const float exponent = float(s.step / s.voxel_step);
    // The step in voxel units as the scene gives it: step / dt0 need not round back to 0.5.
    t.interior_alpha = std::make_unique<AlphaCorrection>(s.step_voxels);
    t.gamma0 = gamma0;
    t.grey = grey;
    for (int i = 0; i < n; ++i) {
        const glm::vec4 c = s.table.lookup(float(double(range.min) + double(range.span()) * i / (n - 1)));
        t.interior[std::size_t(i)] = interior_entry(c, gamma0, exponent, grey);
    }
    t.preintegrated = s.preintegrated;
    if (t.preintegrated) build_preintegration(s.table, range, gamma0, exponent, grey, t.pairs);
}

}  // namespace vs
