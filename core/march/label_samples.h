// The labels of a chunk's samples in the lane kernels: found at the samples' positions, kept in the cache as codes, and drawn over their classification.
#pragma once

#include <cstdint>

#include "core/cache/sample_cache.h"
#include "core/labels/label_look.h"
#include "core/labels/label_mix.h"

namespace vs {

// The LabelMix of each sample of a chunk, as three arrays.
struct LabelMixes {
    static constexpr int kMax = int(SampleCache::kChunk);
    std::uint16_t first[kMax];
    std::uint16_t second[kMax];
    std::uint8_t share[kMax];
    LabelMix at(int j) const { return {first[j], second[j], share[j]}; }
    void set(int j, const LabelMix& m) {
        first[j] = m.first;
        second[j] = m.second;
        share[j] = m.share;
    }
};

// The mixes of n samples at voxel-space positions (qx, qy, qz).
inline void label_mixes(const LabelVolume& map, const float* qx, const float* qy, const float* qz, int n,
                        LabelMixes& out) {
    for (int j = 0; j < n; ++j) out.set(j, label_mix_at<float>(map, {qx[j], qy[j], qz[j]}));
}

// What the cache keeps of n mixes (ChunkLabels): their labels' places in the chunk's palette
// and their shares, or `too_many` where they meet more labels than the palette holds.
inline void encode_label_mixes(const LabelMixes& mixes, int n, ChunkLabels& out) {
    int used = 0;
    auto place = [&](std::uint16_t label) {
        for (int p = 0; p < used; ++p)
            if (out.palette[p] == label) return p;
        if (used == ChunkLabels::kPalette) return -1;
        out.palette[used] = label;
        return used++;
    };
    out.too_many = 0;
    out.used = 0;
    for (int j = 0; j < n; ++j) {
        const int a = place(mixes.first[j]), b = place(mixes.second[j]);
        if (a < 0 || b < 0) {
            out.too_many = 1;
            return;
        }
        out.used = std::uint8_t(used);
        const int shift = 4 * (j & 1);
        out.places[j / 2] = std::uint8_t((out.places[j / 2] & ~(0xF << shift)) | ((a | (b << 2)) << shift));
        out.share[j] = mixes.share[j];
    }
}

// The mixes of n cached samples from what the cache keeps of them; a chunk that kept
// `too_many` has them found again from the map, at the positions `positions(qx, qy, qz)`
// writes: the walk's own, so they are the mixes the walk found.
template <class Positions>
void decode_label_mixes(const LabelVolume& map, const ChunkLabels& kept, int n, const Positions& positions,
                        LabelMixes& out) {
    if (!kept.too_many) {
        for (int j = 0; j < n; ++j) {
            const int places = kept.places[j / 2] >> (4 * (j & 1));
            out.first[j] = kept.palette[places & 3];
            out.second[j] = kept.palette[(places >> 2) & 3];
            out.share[j] = kept.share[j];
        }
        return;
    }
    alignas(64) float qx[LabelMixes::kMax], qy[LabelMixes::kMax], qz[LabelMixes::kMax];
    positions(qx, qy, qz);
    label_mixes(map, qx, qy, qz, n, out);
}

// The labels of a run of samples, as the lane kernels read them: null `first` for none.
struct LabelLanes {
    const std::uint16_t* first = nullptr;
    const std::uint16_t* second = nullptr;
    const std::uint8_t* share = nullptr;
    LabelLanes() = default;
    explicit LabelLanes(const LabelMixes& m) : first(m.first), second(m.second), share(m.share) {}
    explicit operator bool() const { return first != nullptr; }
    LabelMix at(int j) const { return {first[j], second[j], share[j]}; }
    // The same run from its k-th sample.
    LabelLanes from(int k) const {
        LabelLanes l = *this;
        if (first) l.first += k, l.second += k, l.share += k;
        return l;
    }
};

// Whether n cached samples can be drawn through the interior table: each lies inside one label
// (no mix) whose opacity scale is 0 or 1, so scaling the table's corrected opacity by it is
// exact (a fractional scale must scale the opacity before its correction for the step).
inline bool label_fits_interior_table(const LabelLookup& look, const LabelMixes& mixes, int j) {
    if (mixes.share[j] != 255) return false;  // the first label alone
    const float o = look.look(mixes.first[j]).opacity;
    return o == 0.0f || o == 1.0f;
}
inline bool labels_fit_interior_table(const LabelLookup& look, const LabelMixes& mixes, int n) {
    for (int j = 0; j < n; ++j)
        if (!label_fits_interior_table(look, mixes, j)) return false;
    return true;
}

namespace lanes {

// Interior-table rows (premultiplied colour, corrected opacity) of n samples all inside one
// label, drawn with it in place, for samples labels_fit_interior_table accepts: a hidden
// label's rows become zero, a shown one's colour its own (replace) or the map's times it
// (tint). Loops over the lanes, which vectorise.
inline void uniform_label_rows(const LabelLookup& look, std::uint16_t label, float* __restrict r,
                               float* __restrict g, float* __restrict b, float* __restrict a, int n) {
    const LabelLook st = look.look(label);
    const float o = st.opacity;
    if (label != 0 && look.colour_mode() == LabelColourMode::replace) {
        for (int j = 0; j < n; ++j) r[j] = st.colour.x * a[j], g[j] = st.colour.y * a[j], b[j] = st.colour.z * a[j];
    } else if (label != 0 && look.colour_mode() == LabelColourMode::tint) {
        for (int j = 0; j < n; ++j) r[j] *= st.colour.x, g[j] *= st.colour.y, b[j] *= st.colour.z;
    }
    if (o == 1.0f) return;
    for (int j = 0; j < n; ++j) r[j] *= o, g[j] *= o, b[j] *= o, a[j] *= o;
}
// Whether n mixes all lie inside one label (the first's).
inline bool one_label(const LabelMixes& mixes, int n) {
    bool same = true;
    for (int j = 0; j < n; ++j) same = same && mixes.share[j] == 255 && mixes.first[j] == mixes.first[0];
    return same;
}
// uniform_label_rows over each run of samples of one label.
inline void label_rows(const LabelLookup& look, const LabelMixes& mixes, float* r, float* g, float* b, float* a,
                       int n) {
    for (int j0 = 0, j1 = 0; j0 < n; j0 = j1) {
        while (j1 < n && mixes.first[j1] == mixes.first[j0]) ++j1;
        uniform_label_rows(look, mixes.first[j0], r + j0, g + j0, b + j0, a + j0, j1 - j0);
    }
}

// apply_label_mix over n lanes of classified colour (cr, cg, cb) and opacity, in place.
inline void label_terms(const LabelLookup& look, const LabelLanes& labels, float* cr, float* cg, float* cb,
                        float* opacity, int n) {
    for (int j = 0; j < n; ++j) {
        glm::vec3 c(cr[j], cg[j], cb[j]);
        apply_label_mix(look, labels.first[j], labels.second[j], labels.share[j], c, opacity[j]);
        cr[j] = c.x;
        cg[j] = c.y;
        cb[j] = c.z;
    }
}

}  // namespace lanes

}  // namespace vs
