// The labels of a chunk's samples in the lane kernels: found at the samples' positions, and drawn over their classification.
#pragma once

#include <cstdint>

#include "core/cache/sample_cache.h"
#include "core/labels/label_mix.h"

namespace vs {

// The mixes of n samples at voxel-space positions (qx, qy, qz), as the cache keeps them.
inline void label_mixes(const LabelVolume& map, const float* qx, const float* qy, const float* qz, int n,
                        ChunkLabels& out) {
    for (int j = 0; j < n; ++j) {
        const LabelMix m = label_mix_at<float>(map, {qx[j], qy[j], qz[j]});
        out.first[j] = m.first;
        out.second[j] = m.second;
        out.share[j] = m.share;
    }
}

// The labels of a run of samples, as the lane kernels read them: null `first` for none.
struct LabelLanes {
    const std::uint16_t* first = nullptr;
    const std::uint16_t* second = nullptr;
    const std::uint8_t* share = nullptr;
    LabelLanes() = default;
    explicit LabelLanes(const ChunkLabels& l) : first(l.first), second(l.second), share(l.share) {}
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
