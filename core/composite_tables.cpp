// Building the per-edit tables: classification, length-corrected opacity and the opacity prefix.
#include "composite_tables.h"

#include <cmath>

#include <tbb/parallel_for.h>

namespace vs {

std::string composite_tables_key(const RenderSetup& s, int value_bits, const std::string& composite_key) {
    const ValueRange r = s.volume->range();
    return composite_key + "|" + std::to_string(value_bits) + "|" + std::to_string(s.step) + "|" +
           std::to_string(s.voxel_step) + "|" + std::to_string(r.min) + "|" + std::to_string(r.max);
}

void build_composite_tables(const RenderSetup& s, int value_bits, CompositeTables& t) {
    const std::size_t count = std::size_t(1) << value_bits;
    const ValueRange range = s.volume->range();
    const double q_to_value = double(range.span()) / double(count - 1);
    t.classes.resize(count);
    t.interior.resize(count);
    t.opaque_prefix.assign(count + 1, 0);
    const Matte& m = s.matte;
    const float gamma0 = m.active ? float(m.gamma(0.0)) : 1.0f;
    const bool grey = m.active && m.desaturate;
    // A full interior segment is exactly one step long (DESIGN §3's dt_i / dt0).
    const float exponent = float(s.step / s.voxel_step);
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t q) {
        const glm::vec4 c = s.table.lookup(float(double(range.min) + double(q) * q_to_value));
        t.classes[q] = c;
        const float a = std::clamp(gamma0 * c.w, 0.0f, 1.0f);
        const float alpha = a >= 1.0f ? 1.0f : (a > 0.0f ? 1.0f - std::pow(1.0f - a, exponent) : 0.0f);
        glm::vec3 rgb(c);
        if (grey) rgb = glm::vec3(0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z);
        t.interior[q] = glm::vec4(rgb * alpha, alpha);
    });
    for (std::size_t q = 0; q < count; ++q) t.opaque_prefix[q + 1] = t.opaque_prefix[q] + (t.classes[q].w > 0.0f ? 1 : 0);
}

}  // namespace vs
