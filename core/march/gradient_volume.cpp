// The gradient volume's storage: choosing cells or on the fly, building the cells, and the cells' fetch.
#include "gradient_volume.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/io/loader_support.h"
#include "core/march/gradient_slices.h"
#include "core/util/memory_budget.h"
#include "core/util/parallel_for.h"

namespace vs {

// The memory check before loading counts these cells.
static_assert(sizeof(CompactCell) == io::kCellBytesPerVoxel);

GradientStorage GradientVolume::resolve_storage(GradientStorage storage, std::uint64_t voxels) {
    if (storage != GradientStorage::automatic) return storage;
    return gradient_cells_fit(voxels, available_memory_bytes()) ? GradientStorage::cells : GradientStorage::on_the_fly;
}

namespace {

// Nothing is quantised on the fly: the value map is the identity over the range and there is
// no gradient step (and no measuring pass). Cells are refused before measuring when their
// indices would not fit.
CellQuantisation quantisation_for(const Volume& v, const GradientOperator& op, bool on_the_fly) {
    if (on_the_fly) return CellQuantisation(v.range(), true, 0.0);
    if (v.voxel_count() > GradientVolume::kMaxCellVoxels)
        throw std::invalid_argument("sampling.gradient_storage: compact gradient cells hold at most 2^31 voxels; this "
                                    "volume has " + std::to_string(v.voxel_count()) + " (use \"on_the_fly\" or \"auto\")");
    return measure_cells(v, op);
}

}  // namespace

GradientVolume::GradientVolume(const Volume& v, GradientMethod method, GradientStorage storage)
    : op_(v, method), dims_(v.dims()),
      on_the_fly_(resolve_storage(storage, v.voxel_count()) == GradientStorage::on_the_fly),
      quant_(quantisation_for(v, op_, on_the_fly_)) {
    max_index_ = glm::vec3(dims_ - 1);
    last_cell_ = glm::max(dims_ - 2, glm::ivec3(0));
    step_ = glm::ivec3(dims_.x > 1 ? 1 : 0, dims_.y > 1 ? dims_.x : 0, dims_.z > 1 ? dims_.x * dims_.y : 0);
    inv2h_ = glm::vec3(0.5 / v.spacing());
    scale_[0] = quant_.value_scale;
    scale_[1] = scale_[2] = scale_[3] = quant_.gradient_scale;
    offset_[0] = quant_.value_offset;
    offset_[1] = offset_[2] = offset_[3] = 0.0f;
    if (on_the_fly_) {
        // The kernel for the voxels' own element type, chosen once.
        v.voxels().visit([&](const auto* data) { voxels_ = data; });
        on_the_fly_lanes_ = on_the_fly_kernel(v.voxels());
        return;
    }
    cells_.reset(v.voxel_count());
    CompactCell* cells = cells_.data();
    const int nx = dims_.x;
    const CellQuantisation q = quant_;
    parallel_for(0, dims_.z, [&](int k) {
        slice_gradients(v, op_, k, [&](std::size_t first, const float* value, const float* gx, const float* gy, const float* gz) {
            CompactCell* out = cells + first;
            for (int i = 0; i < nx; ++i)
                out[i] = CompactCell{q.quantise_value(value[i]), q.quantise_gradient(gx[i]), q.quantise_gradient(gy[i]),
                                     q.quantise_gradient(gz[i])};
        });
    });
}

void GradientVolume::sample_lanes(const float* __restrict qx, const float* __restrict qy,
                                  const float* __restrict qz, int n, float* __restrict value,
                                  float* __restrict gx, float* __restrict gy, float* __restrict gz) const {
    if (on_the_fly_) return on_the_fly_lanes_(*this, qx, qy, qz, n, value, gx, gy, gz);
    alignas(64) int base[kLanes];
    alignas(64) float fx[kLanes], fy[kLanes], fz[kLanes];
    const float mx = max_index_.x, my = max_index_.y, mz = max_index_.z;
    const int lx = last_cell_.x, ly = last_cell_.y, lz = last_cell_.z;
    // Cell indices fit 32-bit lanes: the constructor refuses cells for more than 2^31 voxels.
    const int row = step_.y, slice = step_.z;  // 0 along single-voxel axes, where the index is 0
    // As sample(): clamped to the data box (NaN to 0), the cell's corner no further than the
    // last cell, the fractions from that corner.
    for (int j = 0; j < n; ++j) {
        float x = qx[j] > 0.0f ? qx[j] : 0.0f, y = qy[j] > 0.0f ? qy[j] : 0.0f, z = qz[j] > 0.0f ? qz[j] : 0.0f;
        x = x < mx ? x : mx;
        y = y < my ? y : my;
        z = z < mz ? z : mz;
        int i = int(x), k = int(y), l = int(z);
        i = i < lx ? i : lx;
        k = k < ly ? k : ly;
        l = l < lz ? l : lz;
        fx[j] = x - float(i);
        fy[j] = y - float(k);
        fz[j] = z - float(l);
        base[j] = l * slice + k * row + i;
    }
    int j = 0;
#if defined(__SSE2__)
    const CompactCell* cells = cells_.data();
    auto at = [&](int p) { return trilinear(cells + base[p], fx[p], fy[p], fz[p]); };
    j = sse::store_rows_as_columns(at, n, value, gx, gy, gz);
#endif
    for (; j < n; ++j) {
        const glm::vec4 s = sample<float>(glm::vec3(qx[j], qy[j], qz[j]));
        value[j] = s.x;
        gx[j] = s.y;
        gy[j] = s.z;
        gz[j] = s.w;
    }
}

}  // namespace vs
