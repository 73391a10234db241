// The labels of a chunk's samples in the lane kernels: found at the samples' positions, kept in the cache as codes, and drawn over their classification.
#pragma once

#include <cstdint>

#include "core/cache/sample_cache.h"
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

// What the cache keeps of n mixes: a sample inside one label keeps it, one across labels kMixed.
inline void label_codes(const LabelMixes& mixes, int n, ChunkLabels& out) {
    for (int j = 0; j < n; ++j) out.label[j] = mixes.first[j] == mixes.second[j] ? mixes.first[j] : ChunkLabels::kMixed;
}

// The mixes of n cached samples from their codes: a sample inside one label is that label
// whole; a mixed one's is found again from the map, at the positions `positions(qx, qy, qz)`
// writes (asked only when the chunk has a mixed sample), so it is the mix the walk found.
template <class Positions>
void expand_label_codes(const LabelVolume& map, const ChunkLabels& codes, int n, const Positions& positions,
                        LabelMixes& out) {
    bool mixed = false;
    for (int j = 0; j < n; ++j) {
        const std::uint16_t l = codes.label[j];
        mixed = mixed || l == ChunkLabels::kMixed;
        out.first[j] = out.second[j] = l;
        out.share[j] = 255;
    }
    if (!mixed) return;
    alignas(64) float qx[LabelMixes::kMax], qy[LabelMixes::kMax], qz[LabelMixes::kMax];
    positions(qx, qy, qz);
    for (int j = 0; j < n; ++j)
        if (codes.label[j] == ChunkLabels::kMixed) out.set(j, label_mix_at<float>(map, {qx[j], qy[j], qz[j]}));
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

namespace lanes {

// apply_label_mix over n lanes of classified colour (cr, cg, cb) and opacity, in place.
inline void label_terms(const LabelLook& look, const LabelLanes& labels, float* cr, float* cg, float* cb,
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
