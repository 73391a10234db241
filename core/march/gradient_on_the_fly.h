// The on-the-fly gradient kernel: value and central-difference gradient of one sample straight from the voxels, at their own width.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <cstring>

#if defined(__SSE4_1__)
#include <immintrin.h>
#endif

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace vs {

// (value, dv/dx, dv/dy, dv/dz) at fractions f of the cell whose first corner is p, for a cell
// whose 4^3 neighbourhood lies inside the grid (no border handling needed; core/README.md,
// Sampling): the central difference at each of the eight corners, exactly as the cells are
// built from, blended trilinearly. Each difference blends as one lerp, so the gradient along x
// is lerp(d(1) - d(-1), d(2) - d(0), fx) per row, then blended across the rows like the value.
// 32 voxels, each read once and widened from T (uint8_t ... float) to float. inv2h is
// 1 / (2 spacing). Equals the float blend of unquantised cells up to float rounding (the cells
// multiply by inv2h per corner, this once at the end).
template <class T>
[[gnu::always_inline]] inline glm::vec4 central_on_the_fly(const T* __restrict p, std::ptrdiff_t row,
                                                          std::ptrdiff_t slice, glm::vec3 f, glm::vec3 inv2h) {
    auto at = [&](std::ptrdiff_t o) { return float(p[o]); };
    auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
    float value[2][2], gx[2][2], gy[2][2], gz[2][2];  // per (z, y) row, blended along x
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y) {
            const std::ptrdiff_t o = z * slice + y * row;
            const float a = at(o - 1), b = at(o), c = at(o + 1), d = at(o + 2);
            value[z][y] = lerp(b, c, f.x);
            gx[z][y] = lerp(c - a, d - b, f.x);
            gy[z][y] = lerp(at(o + row) - at(o - row), at(o + 1 + row) - at(o + 1 - row), f.x);
            gz[z][y] = lerp(at(o + slice) - at(o - slice), at(o + 1 + slice) - at(o + 1 - slice), f.x);
        }
    auto blend = [&](const float (&r)[2][2]) {
        return lerp(lerp(r[0][0], r[0][1], f.y), lerp(r[1][0], r[1][1], f.y), f.z);
    };
    return {blend(value), blend(gx) * inv2h.x, blend(gy) * inv2h.y, blend(gz) * inv2h.z};
}

// central_on_the_fly for any cell, the borders included: each corner's difference one-sided at
// a border and none along a single-voxel axis, exactly as GradientOperator::derivative takes
// it, in float. i0 is the cell's first corner, `step` the index offsets to the +1 neighbour
// (0 along single-voxel axes, whose +1 corner is then the same voxel), inv_h = 1 / spacing.
template <class T>
inline glm::vec4 central_at_border(const T* __restrict data, glm::ivec3 n, glm::ivec3 i0, glm::ivec3 step,
                                   glm::vec3 f, glm::vec3 inv_h) {
    const glm::ivec3 stride(1, n.x, n.x * n.y);
    float c[2][2][2][4];  // [z][y][x] (value, gradient)
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) {
                const glm::ivec3 p(i0.x + (step.x ? x : 0), i0.y + (step.y ? y : 0), i0.z + (step.z ? z : 0));
                const std::ptrdiff_t at = std::ptrdiff_t(p.z) * stride.z + std::ptrdiff_t(p.y) * stride.y + p.x;
                float* out = c[z][y][x];
                out[0] = float(data[at]);
                for (int a = 0; a < 3; ++a) {
                    const int hi = p[a] + 1 < n[a] ? p[a] + 1 : n[a] - 1, lo = p[a] > 0 ? p[a] - 1 : 0;
                    out[a + 1] = hi == lo ? 0.0f
                                          : (float(data[at + std::ptrdiff_t(hi - p[a]) * stride[a]]) -
                                             float(data[at + std::ptrdiff_t(lo - p[a]) * stride[a]])) *
                                                inv_h[a] / float(hi - lo);
                }
            }
    glm::vec4 s;
    auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
    for (int k = 0; k < 4; ++k)
        s[k] = lerp(lerp(lerp(c[0][0][0][k], c[0][0][1][k], f.x), lerp(c[0][1][0][k], c[0][1][1][k], f.x), f.y),
                    lerp(lerp(c[1][0][0][k], c[1][0][1][k], f.x), lerp(c[1][1][0][k], c[1][1][1][k], f.x), f.y), f.z);
    return s;
}

#if defined(__SSE4_1__)
// Four consecutive voxels p[0..3] as floats: one load of 4 T, widened.
template <class T>
[[gnu::always_inline]] inline __m128 load4(const T* p) {
    if constexpr (std::is_same_v<T, float>) {
        return _mm_loadu_ps(p);
    } else if constexpr (sizeof(T) == 1) {
        std::int32_t raw;
        std::memcpy(&raw, p, 4);
        const __m128i r = _mm_cvtsi32_si128(raw);
        return _mm_cvtepi32_ps(std::is_signed_v<T> ? _mm_cvtepi8_epi32(r) : _mm_cvtepu8_epi32(r));
    } else {
        static_assert(sizeof(T) == 2);
        const __m128i r = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
        return _mm_cvtepi32_ps(std::is_signed_v<T> ? _mm_cvtepi16_epi32(r) : _mm_cvtepu16_epi32(r));
    }
}

// central_on_the_fly as one vector (value, dv/dx, dv/dy, dv/dz), from twelve row loads of four
// voxels (x - 1 .. x + 2) instead of 32 scalar ones: the four rows of the cell blended across y
// and z into one row S, whose dot products with the x weights give the value, (0, 1 - fx, fx, 0),
// and the x difference's blend, (-(1 - fx), -fx, 1 - fx, fx); the y (z) differences blend the
// rows one step beyond the cell along y (z) the same way, then take the value's x weights.
// `scale` is (1, 1 / 2hx, 1 / 2hy, 1 / 2hz). The same blend as central_on_the_fly, summed in
// another order (float rounding apart).
template <class T>
[[gnu::always_inline]] inline __m128 central_on_the_fly_sse(const T* __restrict p, std::ptrdiff_t row,
                                                            std::ptrdiff_t slice, float fx, float fy, float fz,
                                                            __m128 scale) {
    auto r = [&](std::ptrdiff_t o) { return load4(p + o - 1); };
    auto mul = [](__m128 a, __m128 b) { return _mm_mul_ps(a, b); };
    auto add = [](__m128 a, __m128 b) { return _mm_add_ps(a, b); };
    auto sub = [](__m128 a, __m128 b) { return _mm_sub_ps(a, b); };
    const __m128 y0 = _mm_set1_ps(1.0f - fy), y1 = _mm_set1_ps(fy), z0 = _mm_set1_ps(1.0f - fz), z1 = _mm_set1_ps(fz);
    const __m128 r00 = r(0), r01 = r(row), r10 = r(slice), r11 = r(slice + row);  // [z][y]
    const __m128 s = add(mul(add(mul(r00, y0), mul(r01, y1)), z0), mul(add(mul(r10, y0), mul(r11, y1)), z1));
    const __m128 gy = add(mul(add(mul(sub(r01, r(-row)), y0), mul(sub(r(2 * row), r00), y1)), z0),
                          mul(add(mul(sub(r11, r(slice - row)), y0), mul(sub(r(slice + 2 * row), r10), y1)), z1));
    const __m128 gz = add(mul(add(mul(sub(r10, r(-slice)), z0), mul(sub(r(2 * slice), r00), z1)), y0),
                          mul(add(mul(sub(r11, r(row - slice)), z0), mul(sub(r(2 * slice + row), r01), z1)), y1));
    const __m128 wv = _mm_setr_ps(0.0f, 1.0f - fx, fx, 0.0f), wx = _mm_setr_ps(-(1.0f - fx), -fx, 1.0f - fx, fx);
    const __m128 sums = _mm_hadd_ps(_mm_hadd_ps(mul(s, wv), mul(s, wx)), _mm_hadd_ps(mul(gy, wv), mul(gz, wv)));
    return mul(sums, scale);
}
#endif

}  // namespace vs
