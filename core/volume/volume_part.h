// A box of a larger grid held by one process of a data-parallel render: where it sits in the whole grid and which samples are its own.
#pragma once

#include <glm/vec3.hpp>

#include "core/volume/physical_space.h"

namespace vs {

struct ValueRange;

// A box of whole-grid voxel indices, half-open: [lo, hi) on each axis.
struct GridBox {
    glm::ivec3 lo{0}, hi{0};
    glm::ivec3 size() const { return hi - lo; }
    bool empty() const { return hi.x <= lo.x || hi.y <= lo.y || hi.z <= lo.z; }
    bool operator==(const GridBox&) const = default;
};

// What a Volume that is one part of a whole grid knows of the whole (Volume::part). The
// renderer then samples, of every ray of the whole grid, only the samples whose position lies
// in `owned`, at exactly the positions a single process would sample the whole grid at, and
// returns a partial image: premultiplied colour over no background, and transmittance
// (core/README.md, "Data-parallel rendering").
//
// `owned` is in continuous whole-grid voxel coordinates q (voxel centres at integers; the whole
// grid spans [0, n-1]): a sample belongs to the part when owned.lo <= q < owned.hi on every axis,
// except that a face on the whole grid's border is unbounded outward, so every sample of a ray
// belongs to exactly one part of a split that tiles [0, n-1]. The part holds the voxels of
// `held` (its own dims are held.size()), which reach `ghost` voxels past every inner face of
// `owned`: trilinear sampling and the gradients at the cell corners need one voxel past a face
// and one more, and the sample before the first owned one (whose value and shade the first
// owned segment reads) lies up to one step outside it.
// The whole grid's measure that the compact gradient cells are quantised by (the largest
// gradient component under each operator, and whether every value is an integer): measured on
// a part alone it would differ from the whole's (a part sees fewer voxels, and the one-sided
// differences at its held box's faces), and so would its samples. Negative: not measured (the
// part then measures its own held voxels, which is exact only for on-the-fly gradients).
struct WholeCells {
    float max_central = -1.0f, max_sobel = -1.0f;
    bool integral = false;
};

struct VolumePart {
    glm::ivec3 whole_dims{0};
    GridBox owned;  // continuous coordinates, see above
    GridBox held;   // voxel indices this Volume holds
    // The whole grid's map to world space (the part's own Volume::physical_space is that of
    // its held box) and the whole grid's value range (the part's Volume::range() is this too,
    // so classification and quantisation agree across parts).
    PhysicalSpace whole_space;
    float whole_min = 0.0f, whole_max = 0.0f;
    WholeCells cells;

    // Whether face `axis` low (`high` false) or high of the owned box lies on the whole grid's border.
    bool on_border(int axis, bool high) const {
        return high ? owned.hi[axis] >= whole_dims[axis] - 1 : owned.lo[axis] <= 0;
    }
    // Whether continuous whole-grid voxel coordinate q belongs to this part.
    bool owns(const glm::dvec3& q) const {
        for (int a = 0; a < 3; ++a) {
            if (!on_border(a, false) && q[a] < double(owned.lo[a])) return false;
            if (!on_border(a, true) && !(q[a] < double(owned.hi[a]))) return false;
        }
        return true;
    }
    // The fewest held voxels past any inner face of `owned`: how far outside it the part can
    // sample exactly (a face on the border needs none).
    int ghost() const {
        int g = 1 << 30;
        for (int a = 0; a < 3; ++a) {
            if (!on_border(a, false)) g = g < owned.lo[a] - held.lo[a] ? g : owned.lo[a] - held.lo[a];
            if (!on_border(a, true)) g = g < held.hi[a] - 1 - owned.hi[a] ? g : held.hi[a] - 1 - owned.hi[a];
        }
        return g;
    }
    // The ghost a render with steps of `step_voxels` voxels needs: the corner gradients' two
    // voxels past a face, and the sample before the first owned one.
    static int ghost_needed(double step_voxels) { return 2 + int(step_voxels + 0.999999); }
};

}  // namespace vs
