// A sample's labels as the renderer draws them: the two labels whose indicators carry its trilinear weight, and how they colour and scale the sample.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "core/labels/label_lookup.h"
#include "core/labels/label_volume.h"

namespace vs {

// The labels of one sample (core/README.md, Labels). The eight voxels a trilinear fetch reads
// carry their labels with their trilinear weights; `first` is the label of the largest summed
// weight, `second` that of the next (the same as `first` where all eight agree), and `share`
// first's part of the two's weight, 0..255. Drawing the sample as the mix of the two labels'
// styles by `share` is the trilinear interpolation of each label's indicator wherever at most
// two labels meet in a cell (nearly every boundary): a hidden label's edge fades over one voxel
// as the scan's own surfaces do, instead of the staircase nearest-voxel labels would draw.
// Where three or more meet, the weights of the others go to these two.
struct LabelMix {
    std::uint16_t first = 0, second = 0;
    std::uint8_t share = 255;
};

// The eight voxels a trilinear fetch at voxel-space point q reads (voxel centres at integers,
// clamped to the grid as the fetch clamps it), corner c at +x if c & 1, +y if c & 2, +z if
// c & 4, with q's fractions within the cell.
template <class T>
struct LabelCell {
    std::uint16_t label[8];
    T f[3];
    bool uniform() const {
        bool same = true;
        for (int c = 1; c < 8; ++c) same = same && label[c] == label[0];
        return same;
    }
};
template <class T>
LabelCell<T> label_cell_at(const LabelVolume& map, glm::vec<3, T> q) {
    const glm::ivec3 n = map.dims();
    LabelCell<T> cell;
    int i0[3], step[3];
    for (int a = 0; a < 3; ++a) {
        const T c = std::clamp(q[a], T(0), T(n[a] - 1));
        i0[a] = std::min(int(c), std::max(n[a] - 2, 0));
        step[a] = i0[a] + 1 < n[a] ? 1 : 0;
        cell.f[a] = c - T(i0[a]);
    }
    const std::size_t nx = std::size_t(n.x), nxy = nx * std::size_t(n.y);
    const std::size_t base = std::size_t(i0[2]) * nxy + std::size_t(i0[1]) * nx + std::size_t(i0[0]);
    const std::size_t dx = std::size_t(step[0]), dy = std::size_t(step[1]) * nx, dz = std::size_t(step[2]) * nxy;
    map.visit([&](const auto* labels) {
        const auto* p = labels + base;
        cell.label[0] = p[0], cell.label[1] = p[dx], cell.label[2] = p[dy], cell.label[3] = p[dy + dx];
        p += dz;
        cell.label[4] = p[0], cell.label[5] = p[dx], cell.label[6] = p[dy], cell.label[7] = p[dy + dx];
    });
    return cell;
}

// The mix at voxel-space point q. The labels are read first: a sample inside one label (nearly
// all) needs no weights.
template <class T>
LabelMix label_mix_at(const LabelVolume& map, glm::vec<3, T> q) {
    const LabelCell<T> cell = label_cell_at(map, q);
    if (cell.uniform()) return {cell.label[0], cell.label[0], 255};
    const T* f = cell.f;
    T weight[8];
    for (int c = 0; c < 8; ++c)
        weight[c] = (c & 1 ? f[0] : T(1) - f[0]) * (c & 2 ? f[1] : T(1) - f[1]) * (c & 4 ? f[2] : T(1) - f[2]);
    const std::uint16_t* label = cell.label;
    // Each distinct label's summed weight; the two largest (ties to the lower corner index).
    std::uint16_t distinct[8];
    T sum[8];
    int count = 0;
    for (int c = 0; c < 8; ++c) {
        int d = 0;
        while (d < count && distinct[d] != label[c]) ++d;
        if (d == count) distinct[count] = label[c], sum[count++] = T(0);
        sum[d] += weight[c];
    }
    int a = 0;
    for (int d = 1; d < count; ++d)
        if (sum[d] > sum[a]) a = d;
    int b = a == 0 ? 1 : 0;
    for (int d = 0; d < count; ++d)
        if (d != a && sum[d] > sum[b]) b = d;
    const T both = sum[a] + sum[b];
    const T share = both > T(0) ? sum[a] / both : T(1);
    return {distinct[a], distinct[b], std::uint8_t(int(share * T(255) + T(0.5)))};
}

// One sample's classified colour and opacity drawn with its labels: the opacity scaled by the
// two labels' opacity scales mixed by `share`, and the colour (unless the mode is off) the mix
// of the two labels' colours weighted by their share of that opacity; unlabelled voxels keep
// the colour map's colour.
template <class T>
inline void apply_label_mix(const LabelLookup& look, std::uint16_t first, std::uint16_t second, std::uint8_t share,
                            glm::vec<3, T>& colour, T& opacity) {
    const LabelLook a = look.look(first);
    const LabelLook b = look.look(second);
    const T wa = T(share) * T(1.0 / 255.0);
    const T fa = wa * T(a.opacity), fb = (T(1) - wa) * T(b.opacity);
    const T f = fa + fb;
    opacity *= f;
    const LabelColourMode mode = look.colour_mode();
    if (mode == LabelColourMode::off || !(f > T(0))) return;
    auto colour_of = [&](std::uint16_t label, const LabelLook& s) {
        if (label == 0) return colour;
        const glm::vec<3, T> c(s.colour);
        return mode == LabelColourMode::replace ? c : colour * c;
    };
    colour = (colour_of(first, a) * fa + colour_of(second, b) * fb) / f;
}

// The share of a sample's weight in the labels for which member(label) holds: the trilinear
// interpolation of that set's indicator (exact where at most two labels meet).
template <class T, class Member>
T label_share(const LabelMix& m, const Member& member) {
    const T first = T(m.share) * T(1.0 / 255.0);
    return (member(m.first) ? first : T(0)) + (member(m.second) ? T(1) - first : T(0));
}

}  // namespace vs
