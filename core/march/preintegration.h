// Pre-integrated classification: tables over (front value, back value) of a ray segment.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/maps/transfer_function.h"

namespace vs {

// (rgb' * alpha, alpha) of a full interior segment classified (rgb, a per dt0), with B = 0:
// gamma0 scales the opacity, alpha is corrected for a segment of `exponent` dt0, rgb' is the
// colour desaturated when `grey`. The one rule for the plain interior table and the
// pre-integrated one, so a segment whose front and back agree is composited identically.
// `correct(a)` may stand in for 1 - (1 - a)^exponent with a closed form (AlphaCorrection).
template <class Correct>
glm::vec4 interior_entry(const glm::vec4& c, float gamma0, bool grey, const Correct& correct) {
    const float a = std::clamp(gamma0 * c.w, 0.0f, 1.0f);
    const float alpha = a >= 1.0f ? 1.0f : (a > 0.0f ? correct(a) : 0.0f);
    glm::vec3 rgb(c);
    if (grey) rgb = glm::vec3(0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z);
    return glm::vec4(rgb * alpha, alpha);
}
inline glm::vec4 interior_entry(const glm::vec4& c, float gamma0, float exponent, bool grey) {
    return interior_entry(c, gamma0, grey, [&](float a) { return 1.0f - std::pow(1.0f - a, exponent); });
}

// One pre-integrated table over kSize x kSize (front, back) value pairs evenly spaced over the
// volume's range, row = front, and its residual. Nodes alone blur every feature of the
// classification narrower than a node, and a short segment (its ends less than a node apart)
// reads nearly only the table's diagonal: pre-integrated renders converged, as the step shrank,
// to the classification resampled at kSize nodes instead of to the classification (on a sphere
// with a sharp shell they grew worse than plain sampling below step 1). The residual is the
// classification minus the bilinear read of the diagonal, at the classification table's
// entries; a segment adds its mean over the segment's values, weighted (ResidualFactors;
// core/README.md, Classification, has the measurements behind both): a segment of one value
// then classifies as a plain sample does, and long ones read the table nearly alone. The mean
// comes from the residual's running integral at the two ends or, for ends less than one entry
// apart, where that difference would cancel, from the residual at the middle; a segment whose
// values see no nonzero entry skips it (`residual_between`).
struct PairTable {
    std::vector<glm::vec4> pairs;              // kSize x kSize
    std::vector<glm::vec4> residual;           // ClassificationTable::kSize
    std::vector<glm::vec4> residual_integral;  // ClassificationTable::kSize: up to each entry
    // ClassificationTable::kSize + 1: the nonzero entries below k (32-bit, so that the lanes'
    // per-segment test vectorises as a gather).
    std::vector<std::int32_t> nonzero_before;

    // Whether any residual entry a read at continuous classification indices in [y_lo, y_hi]
    // (y_lo <= y_hi) interpolates from is nonzero (else the residual adds exactly nothing
    // there). Written out for the vectoriser, as the lanes' kernels are (see chunk_lanes.h).
    static bool residual_between(const std::int32_t* __restrict nonzero_before, float y_lo, float y_hi) {
        constexpr int fine = ClassificationTable::kSize;
        int a = int(y_lo), b = int(y_hi) + 2;
        a = a < 0 ? 0 : (a > fine - 1 ? fine - 1 : a);
        b = b < 0 ? 0 : (b > fine ? fine : b);
        return (b > a) & (nonzero_before[b] != nonzero_before[a]);
    }
    bool residual_between(float y_lo, float y_hi) const { return residual_between(nonzero_before.data(), y_lo, y_hi); }

    // `pairs` (of `size` x `size` nodes) read bilinearly at continuous node indices in
    // [0, size - 1], front then back.
    glm::vec4 bilinear(int size, float x_front, float x_back) const {
        const int i = std::min(int(x_front), size - 2), k = std::min(int(x_back), size - 2);
        const float ff = x_front - float(i), fb = x_back - float(k);
        const glm::vec4* p = &pairs[std::size_t(i) * std::size_t(size) + std::size_t(k)];
        // Front first, as the lanes do (pair_rows).
        const glm::vec4 at_back = p[0] + (p[size] - p[0]) * ff, after = p[1] + (p[size + 1] - p[1]) * ff;
        return at_back + (after - at_back) * fb;
    }

    // `residual` or `residual_integral` read linearly at a continuous classification index.
    static glm::vec4 read(const std::vector<glm::vec4>& t, float y) {
        const int k = std::min(int(y), ClassificationTable::kSize - 2);
        return t[std::size_t(k)] + (t[std::size_t(k) + 1] - t[std::size_t(k)]) * (y - float(k));
    }
};

// How a segment adds the residual (see PairTable), from its ends' continuous classification-
// table indices: `span_factor` times the difference of the residual's integral at the back and
// the front, plus `mid_weight` times the residual at the middle; one of the two is 0. The weight
// is 1 for ends up to one node apart, then 1 / d^2 for d nodes; the mean over the values is the
// integral's difference over their distance, or, for ends less than one entry apart (where the
// difference would cancel), the residual at the middle. One division. The lanes and
// PreintegrationTable::lookup both take it from here.
struct ResidualFactors {
    float span_factor, mid_weight;
    static ResidualFactors of(float y_front, float y_back, float nodes_per_entry) {
        const float dy = y_back - y_front;
        const float ady = dy > 0.0f ? dy : -dy;
        const float d = ady * nodes_per_entry;
        const float d2 = d * d;
        const bool wide = ady >= 1.0f;
        const float factor = 1.0f / ((d2 > 1.0f ? d2 : 1.0f) * (wide ? dy : 1.0f));
        return {wide ? factor : 0.0f, wide ? 0.0f : factor};
    }
};

// Over the (front, back) value pairs (core/README.md, Classification):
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
    PairTable equivalent, interior;
    float min = 0.0f, scale = 0.0f;  // value -> continuous node index
    float node_span = 0.0f;           // the value interval between two nodes
    float fine_per_node = 0.0f;       // classification table entries per node interval

    // Bilinear lookup with the residual (for tests and single segments; the lanes read the
    // rows directly).
    glm::vec4 lookup(const PairTable& t, float front, float back) const {
        auto at = [&](float v) {
            const float x = (v - min) * scale;
            return x > 0.0f ? (x < float(size - 1) ? x : float(size - 1)) : 0.0f;
        };
        const float xf = at(front), xb = at(back);
        const float yf = xf * fine_per_node, yb = xb * fine_per_node;
        const ResidualFactors use = ResidualFactors::of(yf, yb, 1.0f / fine_per_node);
        const glm::vec4 e = t.bilinear(size, xf, xb) +
                            (PairTable::read(t.residual_integral, yb) - PairTable::read(t.residual_integral, yf)) *
                                use.span_factor +
                            PairTable::read(t.residual, 0.5f * (yf + yb)) * use.mid_weight;
        return glm::max(e, glm::vec4(0.0f));
    }
};

// Builds both tables from the classification table for segments of `exponent` dt0, with the
// interior's gamma0 and desaturation (as the plain interior table).
void build_preintegration(const ClassificationTable& table, ValueRange range, float gamma0, float exponent,
                          bool grey, PreintegrationTable& out, int size = PreintegrationTable::kSize);

}  // namespace vs
