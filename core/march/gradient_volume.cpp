// Building the compact cells (a cheap pass for the gradient's largest component, then the integers), the on-the-fly fetch and the exact reference fetch.
#include "gradient_volume.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/io/loader_support.h"
#include "core/march/gradient_on_the_fly.h"
#include "core/util/memory_budget.h"
#include "core/util/parallel_for.h"

namespace vs {

// The memory check before loading counts these cells.
static_assert(sizeof(CompactCell) == io::kCellBytesPerVoxel);

namespace {

// Calls row(j, first, interior) for every row j of slice k (`first` its first voxel index):
// when `interior`, voxels 1 .. n.x - 2 need none of the operator's border handling (the same
// differences with direct offsets, in loops that vectorise) and only voxels 0 and n.x - 1 do;
// otherwise every voxel of the row does.
template <class Row>
void for_each_row(glm::ivec3 n, int k, const Row& row) {
    const bool fast_slice = k > 0 && k + 1 < n.z && n.x > 2 && n.y > 2;
    for (int j = 0; j < n.y; ++j)
        row(j, (std::size_t(k) * n.y + j) * n.x, fast_slice && j > 0 && j + 1 < n.y);
}

// Calls row(first, value, gx, gy, gz) for every row of slice k, the arrays holding the row's
// values and float gradients (n.x each, `first` the row's first voxel index).
template <class Row>
void slice_gradients(const Volume& v, const GradientOperator& op, int k, const Row& row) {
    const glm::ivec3 n = v.dims();
    std::vector<float> buffer(4 * std::size_t(n.x));
    float* __restrict value = buffer.data();
    float* __restrict gx = value + n.x;
    float* __restrict gy = gx + n.x;
    float* __restrict gz = gy + n.x;
    const glm::dvec3 inv2h = 0.5 / v.spacing();
    const std::ptrdiff_t sy = n.x, sz = std::ptrdiff_t(n.x) * n.y;
    // The operator's Sobel difference along offset se, weights (1, 2, 1) across su and sw.
    auto sobel = [](const auto* p, std::ptrdiff_t se, std::ptrdiff_t su, std::ptrdiff_t sw) {
        double sum = 0.0;
        for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b) {
                const auto* q = p + a * su + b * sw;
                sum += (a == 0 ? 2.0 : 1.0) * (b == 0 ? 2.0 : 1.0) * (double(q[se]) - double(q[-se]));
            }
        return sum / 16.0;
    };
    for_each_row(n, k, [&](int j, std::size_t first, bool interior) {
        auto general = [&](int i) {
            const glm::dvec4 c = op.cell(i, j, k);
            value[i] = float(c.x);
            gx[i] = float(c.y);
            gy[i] = float(c.z);
            gz[i] = float(c.w);
        };
        if (interior) {
            general(0);
            general(n.x - 1);
            v.voxels().visit([&](const auto* data) {
                const auto* d = data + first;
                if (op.sobel()) {
                    for (int i = 1; i + 1 < n.x; ++i) {
                        value[i] = d[i];
                        gx[i] = float(sobel(d + i, 1, sy, sz) * inv2h.x);
                        gy[i] = float(sobel(d + i, sy, sz, 1) * inv2h.y);
                        gz[i] = float(sobel(d + i, sz, 1, sy) * inv2h.z);
                    }
                } else {
                    for (int i = 1; i + 1 < n.x; ++i) {
                        value[i] = d[i];
                        gx[i] = float((d[i + 1] - d[i - 1]) * inv2h.x);
                        gy[i] = float((d[i + sy] - d[i - sy]) * inv2h.y);
                        gz[i] = float((d[i + sz] - d[i - sz]) * inv2h.z);
                    }
                }
            });
        } else {
            for (int i = 0; i < n.x; ++i) general(i);
        }
        row(first, value, gx, gy, gz);
    });
}

// The first pass: the largest gradient component, and whether every value - min is an
// integer (tested as: the minimum and every value are integers). For central differences the
// interior needs no gradients at all: a component there is float(float(d[+1] - d[-1]) * inv2h)
// as slice_gradients computes it, which rounds monotonically in |d[+1] - d[-1]|, so the largest
// one is the largest absolute difference along the axis times inv2h, exactly. That leaves a
// loop of subtractions and maxima the compiler vectorises (the build's two passes cost about
// 1.15x one, against 1.9x with the gradients). Sobel, and the voxels that need the operator's border handling, go
// through the gradients themselves.
CellQuantisation measure(const Volume& v, const GradientOperator& op) {
    const glm::ivec3 n = v.dims();
    const int nx = n.x, nz = n.z;
    const glm::dvec3 inv2h = 0.5 / v.spacing();
    const std::ptrdiff_t sy = nx, sz = std::ptrdiff_t(nx) * n.y;
    std::vector<float> slice_max(std::size_t(nz), 0.0f);
    std::vector<std::uint8_t> slice_integral(std::size_t(nz), 1);
    parallel_for(0, nz, [&](int k) {
        float m = 0.0f;
        bool integral = true;
        auto take = [&](float value, float gx, float gy, float gz) {
            m = std::max(m, std::max(std::abs(gx), std::max(std::abs(gy), std::abs(gz))));
            integral &= value == std::floor(value);
        };
        if (op.sobel()) {
            slice_gradients(v, op, k, [&](std::size_t, const float* value, const float* gx, const float* gy, const float* gz) {
                for (int i = 0; i < nx; ++i) take(value[i], gx[i], gy[i], gz[i]);
            });
        } else {
            float dx = 0.0f, dy = 0.0f, dz = 0.0f;  // the interior's largest |d[+1] - d[-1]| per axis
            for_each_row(n, k, [&](int j, std::size_t first, bool interior) {
                auto general = [&](int i) {
                    const glm::dvec4 c = op.cell(i, j, k);
                    take(float(c.x), float(c.y), float(c.z), float(c.w));
                };
                if (!interior) {
                    for (int i = 0; i < nx; ++i) general(i);
                    return;
                }
                general(0);
                general(nx - 1);
                // The absolute differences compared as their bit patterns, which order
                // non-negative finite floats as their values do: GCC vectorises integer maxima,
                // not float ones (it must keep NaN and -0 semantics).
                // Narrow integers convert exactly, and their differences are exact in float
                // as in the build's integer arithmetic; they are integral by type.
                // Locals of the lambda, so the maxima stay in registers and the loop vectorises.
                const std::ptrdiff_t row = sy, slice = sz;
                std::uint32_t rx = 0, ry = 0, rz = 0;
                int non_integral = 0;
                v.voxels().visit([&](const auto* data) {
                    using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
                    const T* __restrict d = data + first;
                    std::uint32_t mx = 0, my = 0, mz = 0;
                    int n_non_integral = 0;
                    for (int i = 1; i + 1 < nx; ++i) {
                        const std::uint32_t ax = std::bit_cast<std::uint32_t>(std::abs(float(d[i + 1]) - float(d[i - 1])));
                        const std::uint32_t ay = std::bit_cast<std::uint32_t>(std::abs(float(d[i + row]) - float(d[i - row])));
                        const std::uint32_t az =
                            std::bit_cast<std::uint32_t>(std::abs(float(d[i + slice]) - float(d[i - slice])));
                        mx = ax > mx ? ax : mx;
                        my = ay > my ? ay : my;
                        mz = az > mz ? az : mz;
                        if constexpr (std::is_floating_point_v<T>) n_non_integral += d[i] != std::floor(d[i]);
                    }
                    rx = mx, ry = my, rz = mz, non_integral = n_non_integral;
                });
                dx = std::max(dx, std::bit_cast<float>(rx));
                dy = std::max(dy, std::bit_cast<float>(ry));
                dz = std::max(dz, std::bit_cast<float>(rz));
                integral &= non_integral == 0;
            });
            m = std::max(m, std::max(float(double(dx) * inv2h.x),
                                     std::max(float(double(dy) * inv2h.y), float(double(dz) * inv2h.z))));
        }
        slice_max[std::size_t(k)] = m;
        slice_integral[std::size_t(k)] = integral;
    });
    const float max_gradient = *std::max_element(slice_max.begin(), slice_max.end());
    const float min = v.range().min;
    const bool integral = min == std::floor(min) &&
                          std::all_of(slice_integral.begin(), slice_integral.end(), [](std::uint8_t b) { return b != 0; });
    return CellQuantisation(v.range(), integral, max_gradient);
}

}  // namespace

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
    return measure(v, op);
}

}  // namespace

bool GradientVolume::wants_bricks(BrickLayout layout, GradientStorage resolved, GradientMethod method) {
    return layout == BrickLayout::on && resolved == GradientStorage::on_the_fly && method == GradientMethod::central;
}

GradientVolume::GradientVolume(const Volume& v, GradientMethod method, GradientStorage storage,
                               std::shared_ptr<const VoxelBricks> bricks)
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
        v.voxels().visit([&](const auto* data) {
            using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
            voxels_ = data;
            on_the_fly_lanes_ = &GradientVolume::on_the_fly_lanes<T>;
        });
        if (bricks && !op_.sobel()) {
            if (bricks->type() != v.voxels().type() || bricks->dims() != dims_)
                throw std::invalid_argument("GradientVolume: the bricks are not of this volume's voxels");
            bricks_ = std::move(bricks);
        }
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

// As sample(): each point clamped to the data box (NaN to 0), its cell's corner no further than
// the last cell, the fractions from that corner. Central differences on cells whose 4^3
// neighbourhood is inside take central_on_the_fly (twelve row loads with SSE4.1), those at the
// borders central_at_border; Sobel, a slower generic path, takes the exact fetch's corners in
// double.
template <class T>
void GradientVolume::on_the_fly_lanes(const GradientVolume& g, const float* __restrict qx, const float* __restrict qy,
                                      const float* __restrict qz, int n, float* __restrict value, float* __restrict gx,
                                      float* __restrict gy, float* __restrict gz) {
    const T* __restrict data = static_cast<const T*>(g.voxels_);
    const glm::ivec3 lo(1), hi = g.dims_ - 3;  // the cell origins with no border handling
    const bool central = !g.op_.sobel();
    const std::ptrdiff_t row = g.dims_.x, slice = std::ptrdiff_t(g.dims_.x) * g.dims_.y;
    // Interior cells read the bricks when there are any (core/README.md, Volumes): the same
    // kernel on the same values, only the addressing differs, so the result is bit-identical.
    const VoxelBricks* bricks = g.bricks_.get();
    const T* __restrict src = bricks ? static_cast<const T*>(bricks->data()) : data;
    const std::ptrdiff_t src_row = bricks ? VoxelBricks::kRow : row, src_slice = bricks ? VoxelBricks::kSlice : slice;
    alignas(64) std::ptrdiff_t base[kLanes];
    alignas(64) float fx[kLanes], fy[kLanes], fz[kLanes];
    alignas(64) glm::ivec3 corner[kLanes];
    bool inside[kLanes];
    for (int j = 0; j < n; ++j) {
        // Selects, as in sample_lanes, so NaN clamps to 0.
        glm::vec3 q(qx[j] > 0.0f ? qx[j] : 0.0f, qy[j] > 0.0f ? qy[j] : 0.0f, qz[j] > 0.0f ? qz[j] : 0.0f);
        q = glm::vec3(q.x < g.max_index_.x ? q.x : g.max_index_.x, q.y < g.max_index_.y ? q.y : g.max_index_.y,
                      q.z < g.max_index_.z ? q.z : g.max_index_.z);
        const glm::ivec3 i0 = glm::min(glm::ivec3(q), g.last_cell_);
        fx[j] = q.x - float(i0.x);
        fy[j] = q.y - float(i0.y);
        fz[j] = q.z - float(i0.z);
        corner[j] = i0;
        base[j] = bricks ? std::ptrdiff_t(bricks->offset(i0)) : std::ptrdiff_t(i0.z) * slice + std::ptrdiff_t(i0.y) * row + i0.x;
        inside[j] = central && glm::all(glm::greaterThanEqual(i0, lo)) && glm::all(glm::lessThanEqual(i0, hi));
    }
    // Central differences at the borders in float, Sobel by the exact fetch's corners.
    const glm::vec3 inv_h = 2.0f * g.inv2h_;
    auto border = [&](int l) {
        const glm::vec3 f(fx[l], fy[l], fz[l]);
        return central ? central_at_border(data, g.dims_, corner[l], g.step_, f, inv_h)
                       : glm::vec4(g.sample_exact(corner[l], glm::dvec3(f)));
    };
    int j = 0;
#if defined(__SSE4_1__)
    const __m128 scale = _mm_setr_ps(1.0f, g.inv2h_.x, g.inv2h_.y, g.inv2h_.z);
    auto at = [&](int l) {
        if (inside[l]) return central_on_the_fly_sse(src + base[l], src_row, src_slice, fx[l], fy[l], fz[l], scale);
        const glm::vec4 s = border(l);
        return _mm_loadu_ps(&s.x);
    };
    j = sse::store_rows_as_columns(at, n, value, gx, gy, gz);
    for (; j < n; ++j) {
        alignas(16) float s[4];
        _mm_store_ps(s, at(j));
        value[j] = s[0];
        gx[j] = s[1];
        gy[j] = s[2];
        gz[j] = s[3];
    }
#else
    for (; j < n; ++j) {
        const glm::vec3 f(fx[j], fy[j], fz[j]);
        const glm::vec4 s = inside[j] ? central_on_the_fly(src + base[j], src_row, src_slice, f, g.inv2h_) : border(j);
        value[j] = s.x;
        gx[j] = s.y;
        gy[j] = s.z;
        gz[j] = s.w;
    }
#endif
}

glm::dvec4 GradientVolume::sample_exact(glm::ivec3 i0, glm::dvec3 f) const {
    glm::dvec4 c[2][2][2];  // the eight corners' (value, gradient), [z][y][x]
    const glm::ivec3 n = dims_;
    if (glm::all(glm::greaterThanEqual(i0, glm::ivec3(1))) && glm::all(glm::lessThan(i0 + 2, n))) {
        // Away from the borders the operator needs no clamping: the 4^3 voxels around the
        // cell, read once, give all eight corners (the same differences as
        // GradientOperator::derivative, which the reference would otherwise evaluate with its
        // border handling 24 times per sample).
        double b[64];
        op_.volume().voxels().visit([&](const auto* data) {
            for (int z = 0; z < 4; ++z)
                for (int y = 0; y < 4; ++y) {
                    const auto* row = data + index(i0.x - 1, i0.y - 1 + y, i0.z - 1 + z);
                    for (int x = 0; x < 4; ++x) b[z * 16 + y * 4 + x] = double(row[x]);
                }
        });
        const int stride[3] = {1, 4, 16};
        const glm::dvec3 inv2h = 0.5 / op_.volume().spacing();
        for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 2; ++x) {
                    const int at = (z + 1) * 16 + (y + 1) * 4 + (x + 1);
                    glm::dvec4& out = c[z][y][x];
                    out.x = b[at];
                    for (int axis = 0; axis < 3; ++axis) {
                        const int se = stride[axis], su = stride[(axis + 1) % 3], sw = stride[(axis + 2) % 3];
                        double d = b[at + se] - b[at - se];
                        if (op_.sobel()) {
                            d = 0.0;
                            for (int u = -1; u <= 1; ++u)
                                for (int w = -1; w <= 1; ++w) {
                                    const int o = at + u * su + w * sw;
                                    d += (u == 0 ? 2.0 : 1.0) * (w == 0 ? 2.0 : 1.0) * (b[o + se] - b[o - se]);
                                }
                            d /= 16.0;
                        }
                        out[axis + 1] = d * inv2h[axis];
                    }
                }
    } else {
        // The +1 corner is the same voxel along single-voxel axes, as the cells' zero steps.
        const glm::ivec3 i1 = i0 + glm::ivec3(glm::notEqual(step_, glm::ivec3(0)));
        for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 2; ++x) c[z][y][x] = op_.cell(x ? i1.x : i0.x, y ? i1.y : i0.y, z ? i1.z : i0.z);
    }
    auto mix = [](const glm::dvec4& a, const glm::dvec4& b, double t) { return a + (b - a) * t; };
    const glm::dvec4 c00 = mix(c[0][0][0], c[0][0][1], f.x);
    const glm::dvec4 c10 = mix(c[0][1][0], c[0][1][1], f.x);
    const glm::dvec4 c01 = mix(c[1][0][0], c[1][0][1], f.x);
    const glm::dvec4 c11 = mix(c[1][1][0], c[1][1][1], f.x);
    return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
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
