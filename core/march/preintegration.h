// Pre-integrated classification: tables over (front value, back value) of a ray segment.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/maps/transfer_function.h"

namespace vs {

// (rgb' * alpha, alpha) of a full interior segment classified (rgb, a per dt0), with B = 0:
// gamma0 scales the opacity, alpha is corrected for a segment of `exponent` dt0, rgb' is the
// colour desaturated when `grey`. The one rule for the plain interior table and the
// pre-integrated one, so a segment whose front and back agree is composited identically.
inline glm::vec4 interior_entry(const glm::vec4& c, float gamma0, float exponent, bool grey) {
    const float a = std::clamp(gamma0 * c.w, 0.0f, 1.0f);
    const float alpha = a >= 1.0f ? 1.0f : (a > 0.0f ? 1.0f - std::pow(1.0f - a, exponent) : 0.0f);
    glm::vec3 rgb(c);
    if (grey) rgb = glm::vec3(0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z);
    return glm::vec4(rgb * alpha, alpha);
}

// Over kSize x kSize (front, back) value pairs evenly spaced over the volume's range, row =
// front (core/README.md, Classification):
// - `equivalent`: the classification (rgb, a per dt0) of a full-length segment along which
//   the value runs linearly from front to back: a gives the segment's optical depth (a = 1 -
//   exp(-mean extinction), the extinction of opacity a being -ln(1 - a) per dt0), so any
//   length, gamma and desaturation correct it as a plain sample's; rgb is the colour the
//   segment shows divided by its opacity, found by compositing it in four parts, each with its
//   extinction-weighted colour (so the back of a dense segment is seen through its front).
// - `interior`: interior_entry of `equivalent` for a full-length segment with B = 0.
// Built from prefix integrals of the extinction and of colour times extinction over the
// classification table's 4096 entries: O(kSize^2), five exps and one pow an entry.
struct PreintegrationTable {
    static constexpr int kSize = 128;  // see core/README.md, Classification, for the choice
    int size = 0;  // kSize when built (tests build other sizes to measure the error)
    std::vector<glm::vec4> equivalent, interior;
    float min = 0.0f, scale = 0.0f;  // value -> continuous node index
    float node_span = 0.0f;           // the value interval between two nodes

    // Bilinear lookup (for tests and single segments; the lanes read the rows directly).
    glm::vec4 lookup(const std::vector<glm::vec4>& t, float front, float back) const {
        auto at = [&](float v, int& i) {
            float x = (v - min) * scale;
            x = x > 0.0f ? x : 0.0f;
            x = x > float(size - 1) ? float(size - 1) : x;
            i = std::min(int(x), size - 2);
            return x - float(i);
        };
        int i, k;
        const float ff = at(front, i), fb = at(back, k);
        const glm::vec4* p = &t[std::size_t(i) * size + k];
        const glm::vec4 lo = p[0] + (p[1] - p[0]) * fb, hi = p[size] + (p[size + 1] - p[size]) * fb;
        return lo + (hi - lo) * ff;
    }
};

// Builds both tables from the classification table for segments of `exponent` dt0, with the
// interior's gamma0 and desaturation (as the plain interior table).
void build_preintegration(const ClassificationTable& table, ValueRange range, float gamma0, float exponent,
                          bool grey, PreintegrationTable& out, int size = PreintegrationTable::kSize);

}  // namespace vs
