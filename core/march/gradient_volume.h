// The volume interleaved with its precomputed gradient, read by one trilinear fetch per sample.
#pragma once

#include <memory>
#include <type_traits>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/util/huge_page_array.h"
#include "core/scene/scene.h"
#include "core/util/sse_lanes.h"

namespace vs {

// Per voxel (value, dv/dx, dv/dy, dv/dz), gradient in world units. Interleaving the value with
// the gradient makes a sample one pass over 8 neighbouring 16-byte cells instead of 4 passes.
class GradientVolume {
public:
    GradientVolume(const Volume& volume, GradientMethod method);

    // Trilinear interpolation at a voxel-space point, clamped to the data box. T is float for
    // the fast path and double for the reference mode.
    template <class T>
    [[gnu::always_inline]] inline glm::vec<4, T> sample(glm::vec<3, T> q) const {
        using V3 = glm::vec<3, T>;
        q = glm::clamp(q, V3(0), V3(max_index_));
        glm::ivec3 i0(q);
        i0 = glm::min(i0, last_cell_);
        const V3 f = q - V3(i0);
        const glm::vec4* c = cells_.data() + index(i0.x, i0.y, i0.z);
        const std::size_t dx = step_.x, dy = step_.y, dz = step_.z;
#if defined(__SSE2__)
        // The float path (every fresh and cache-fill sample) with each cell one 16-byte load:
        // GCC keeps glm's vec4 arithmetic scalar, four loads and lerps per cell.
        if constexpr (std::is_same_v<T, float>) {
            glm::vec4 out;
            _mm_storeu_ps(&out.x, trilinear(c, dx, dy, dz, _mm_set1_ps(f.x), _mm_set1_ps(f.y), _mm_set1_ps(f.z)));
            return out;
        }
#endif
        using V4 = glm::vec<4, T>;
        auto mix = [](const V4& a, const V4& b, T t) { return a + (b - a) * t; };
        const V4 c00 = mix(V4(c[0]), V4(c[dx]), f.x);
        const V4 c10 = mix(V4(c[dy]), V4(c[dy + dx]), f.x);
        const V4 c01 = mix(V4(c[dz]), V4(c[dz + dx]), f.x);
        const V4 c11 = mix(V4(c[dz + dy]), V4(c[dz + dy + dx]), f.x);
        return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
    }

    // sample<float> at n <= kLanes voxel-space points (qx, qy, qz), into the value and the
    // gradient's three components: the cell arithmetic as loops over the lanes, which
    // vectorise, then per point its eight cells as 16-byte loads and the lerps, four points
    // transposed into the four arrays at a time. The cache fill's fetch.
    static constexpr int kLanes = 32;
    void sample_lanes(const float* qx, const float* qy, const float* qz, int n, float* value, float* gx,
                      float* gy, float* gz) const;

    std::size_t bytes() const { return cells_.size() * sizeof(glm::vec4); }

private:
#if defined(__SSE2__)
    // The eight cells from corner c (neighbours dx, dy, dz cells away) interpolated at fractions
    // (tx, ty, tz), each cell one 16-byte load.
    static __m128 trilinear(const glm::vec4* c, std::size_t dx, std::size_t dy, std::size_t dz, __m128 tx,
                            __m128 ty, __m128 tz) {
        auto cell = [&](std::size_t o) { return _mm_loadu_ps(&c[o].x); };
        const __m128 c00 = sse::lerp(cell(0), cell(dx), tx);
        const __m128 c10 = sse::lerp(cell(dy), cell(dy + dx), tx);
        const __m128 c01 = sse::lerp(cell(dz), cell(dz + dx), tx);
        const __m128 c11 = sse::lerp(cell(dz + dy), cell(dz + dy + dx), tx);
        return sse::lerp(sse::lerp(c00, c10, ty), sse::lerp(c01, c11, ty), tz);
    }
#endif
    std::size_t index(int i, int j, int k) const {
        return (std::size_t(k) * dims_.y + j) * dims_.x + i;
    }
    glm::ivec3 dims_;
    glm::vec3 max_index_;
    glm::ivec3 last_cell_;    // the last cell origin along each axis (0 for single-voxel axes)
    glm::ivec3 step_;         // index offsets to the +1 neighbour, 0 on single-voxel axes
    HugePageArray<glm::vec4> cells_;
};

}  // namespace vs
