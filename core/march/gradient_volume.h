// The volume's values and gradients for the samplers: compact 8-byte cells read by one trilinear fetch, or computed from the voxels on the fly.
#pragma once

#include <cstdint>
#include <type_traits>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/march/cell_quantisation.h"
#include "core/march/gradient_operator.h"
#include "core/scene/scene.h"
#include "core/util/huge_page_array.h"
#include "core/util/sse_lanes.h"

namespace vs {

// Per voxel (value, dv/dx, dv/dy, dv/dz) as four 16-bit integers (CellQuantisation), gradient
// in world units. Interleaving the value with the gradient makes a sample one pass over 8
// neighbouring 8-byte cells. The float path (sample<float>, sample_lanes) reads the cells;
// the reference mode (sample<double>) evaluates the GradientOperator on the Volume's own
// values in double, so it does not inherit the quantisation. Keeps a reference to the Volume,
// which must outlive it (RenderCaches rebuilds it for every new volume).
//
// Stored on the fly (GradientStorage::on_the_fly) it keeps no cells: the float path reads the
// Volume's voxels and differences them at the sample's eight corners with the same operator
// (central_on_the_fly inside, central_at_border at the borders, sample_exact's corners for
// Sobel), so it is
// the blend of unquantised cells up to float rounding. The mode is chosen once, here; callers
// see the same interface either way.
class GradientVolume {
public:
    // Cell indices are 32-bit in the lane kernels.
    static constexpr std::size_t kMaxCellVoxels = std::size_t(1) << 31;
    // `automatic` resolves with resolve_storage(). Cells are refused (std::invalid_argument)
    // for a volume of more than kMaxCellVoxels voxels.
    GradientVolume(const Volume& volume, GradientMethod method, GradientStorage storage = GradientStorage::cells);

    // cells or on_the_fly: `automatic` keeps cells exactly when gradient_cells_fit() says they
    // fit the memory available now.
    static GradientStorage resolve_storage(GradientStorage storage, std::uint64_t voxels);
    GradientStorage storage() const { return on_the_fly_ ? GradientStorage::on_the_fly : GradientStorage::cells; }

    // Trilinear interpolation at a voxel-space point, clamped to the data box. T is float for
    // the fast path and double for the reference mode.
    template <class T>
    [[gnu::always_inline]] inline glm::vec<4, T> sample(glm::vec<3, T> q) const {
        using V3 = glm::vec<3, T>;
        q = glm::clamp(q, V3(0), V3(max_index_));
        glm::ivec3 i0(q);
        i0 = glm::min(i0, last_cell_);
        const V3 f = q - V3(i0);
        if constexpr (std::is_same_v<T, double>) {
            return sample_exact(i0, f);
        } else {
            if (on_the_fly_) {
                glm::vec4 out;
                on_the_fly_lanes_(*this, &q.x, &q.y, &q.z, 1, &out.x, &out.y, &out.z, &out.w);
                return out;
            }
            const CompactCell* c = cells_.data() + index(i0.x, i0.y, i0.z);
#if defined(__SSE2__)
            glm::vec4 out;
            _mm_storeu_ps(&out.x, trilinear(c, f.x, f.y, f.z));
            return out;
#else
            auto widen = [&](std::size_t o) { return glm::vec4(c[o].value, c[o].gx, c[o].gy, c[o].gz); };
            const std::size_t dx = step_.x, dy = step_.y, dz = step_.z;
            auto mix = [](const glm::vec4& a, const glm::vec4& b, float t) { return a + (b - a) * t; };
            const glm::vec4 c00 = mix(widen(0), widen(dx), f.x);
            const glm::vec4 c10 = mix(widen(dy), widen(dy + dx), f.x);
            const glm::vec4 c01 = mix(widen(dz), widen(dz + dx), f.x);
            const glm::vec4 c11 = mix(widen(dz + dy), widen(dz + dy + dx), f.x);
            return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z) * glm::vec4(scale_[0], scale_[1], scale_[2], scale_[3]) +
                   glm::vec4(offset_[0], 0.0f, 0.0f, 0.0f);
#endif
        }
    }

    // sample<float> at n <= kLanes voxel-space points (qx, qy, qz), into the value and the
    // gradient's three components: the cell arithmetic as loops over the lanes, which
    // vectorise, then per point its eight cells and the lerps, four points transposed into the
    // four arrays at a time. The cache fill's fetch.
    static constexpr int kLanes = 32;
    void sample_lanes(const float* qx, const float* qy, const float* qz, int n, float* value, float* gx,
                      float* gy, float* gz) const;

    // What the integers stand for, and the stated bounds of the float path against the floats
    // (with cells only: on the fly nothing is quantised and these bounds are not measured).
    const CellQuantisation& quantisation() const { return quant_; }
    // The cells' bytes: 0 on the fly.
    std::size_t bytes() const { return cells_.size() * sizeof(CompactCell); }

private:
    glm::dvec4 sample_exact(glm::ivec3 i0, glm::dvec3 f) const;
    // sample_lanes on the fly for voxels of type T (one of these is chosen when built).
    template <class T>
    static void on_the_fly_lanes(const GradientVolume& g, const float* qx, const float* qy, const float* qz, int n,
                                 float* value, float* gx, float* gy, float* gz);
    using LanesKernel = void (*)(const GradientVolume&, const float*, const float*, const float*, int, float*, float*,
                                 float*, float*);
    // on_the_fly_lanes for the voxels' element type (gradient_fetch.cpp).
    static LanesKernel on_the_fly_kernel(const VoxelStorage& voxels);
#if defined(__SSE2__)
    // Cell c + o as four floats of its integers.
    static __m128 widen(const CompactCell* c) {
        const __m128i raw = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(c));
#if defined(__SSE4_1__)
        return _mm_cvtepi32_ps(_mm_cvtepi16_epi32(raw));
#else
        return _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(raw, raw), 16));  // sign-extends
#endif
    }
    // The eight cells from corner c interpolated at fractions (tx, ty, tz), then dequantised.
    [[gnu::always_inline]] __m128 trilinear(const CompactCell* c, float tx, float ty, float tz) const {
        const std::size_t dx = step_.x, dy = step_.y, dz = step_.z;
#if defined(__AVX2__)
        // A cell and its +x neighbour are adjacent: one 16-byte load and one widening to eight
        // floats, so four loads per sample; the y and z lerps run on both at once.
        auto pair = [&](std::size_t o) {
            const __m128i raw = dx ? _mm_loadu_si128(reinterpret_cast<const __m128i*>(c + o))
                                   : _mm_set1_epi64x(*reinterpret_cast<const long long*>(c + o));
            return _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(raw));
        };
        auto lerp8 = [](__m256 a, __m256 b, __m256 t) { return _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), t)); };
        const __m256 ty8 = _mm256_set1_ps(ty), tz8 = _mm256_set1_ps(tz);
        const __m256 yz = lerp8(lerp8(pair(0), pair(dy), ty8), lerp8(pair(dz), pair(dz + dy), ty8), tz8);
        const __m128 blend = sse::lerp(_mm256_castps256_ps128(yz), _mm256_extractf128_ps(yz, 1), _mm_set1_ps(tx));
#else
        const __m128 x = _mm_set1_ps(tx), y = _mm_set1_ps(ty), z = _mm_set1_ps(tz);
        auto cell = [&](std::size_t o) { return widen(c + o); };
        const __m128 c00 = sse::lerp(cell(0), cell(dx), x);
        const __m128 c10 = sse::lerp(cell(dy), cell(dy + dx), x);
        const __m128 c01 = sse::lerp(cell(dz), cell(dz + dx), x);
        const __m128 c11 = sse::lerp(cell(dz + dy), cell(dz + dy + dx), x);
        const __m128 blend = sse::lerp(sse::lerp(c00, c10, y), sse::lerp(c01, c11, y), z);
#endif
        return _mm_add_ps(_mm_mul_ps(blend, _mm_load_ps(scale_)), _mm_load_ps(offset_));
    }
#endif
    std::size_t index(int i, int j, int k) const {
        return (std::size_t(k) * dims_.y + j) * dims_.x + i;
    }
    GradientOperator op_;
    glm::ivec3 dims_;
    glm::vec3 max_index_;
    glm::ivec3 last_cell_;    // the last cell origin along each axis (0 for single-voxel axes)
    glm::ivec3 step_;         // index offsets to the +1 neighbour, 0 on single-voxel axes
    bool on_the_fly_;  // before quant_, which it decides
    CellQuantisation quant_;
    alignas(16) float scale_[4];   // (value_scale, gradient_scale x 3)
    alignas(16) float offset_[4];  // (value_offset, 0, 0, 0)
    HugePageArray<CompactCell> cells_;
    LanesKernel on_the_fly_lanes_ = nullptr;
    const void* voxels_ = nullptr;  // on the fly: the Volume's first voxel
    glm::vec3 inv2h_;               // 1 / (2 spacing)
};

}  // namespace vs
