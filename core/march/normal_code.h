// The 16-bit normal code the sample cache stores: the octahedral map of the unit normal, 8 bits a side.
#pragma once

#include <cmath>
#include <cstdint>

namespace vs {

// A unit normal N folded onto the octahedron |x| + |y| + |z| = 1, its lower half (z < 0) unfolded
// over the corners of the upper one, and the square [-1, 1]^2 quantised to 256 x 256: code =
// qy * 256 + qx (Cigolle et al. 2014, "A survey of efficient representations for independent
// unit vectors"; written here because it is a few lines of arithmetic over lanes that no Debian
// library offers in that shape). The four corners of the square all stand for N = (0, 0, -1), so
// one of them is free to mean "no normal" (|gradient| at or below the shader's min_gradient:
// ambient only); encoding sends that corner to the opposite one, the same direction.
// With rounding to the nearest node the direction is within about 0.6 degrees of N
// (tests/march/normal_code_test.cpp measures it), which keeps table shading within the
// accuracy budget (core/README.md, Shading).
namespace normal_code {

constexpr std::uint16_t kNone = 0xFFFF;  // no normal: ambient only
constexpr int kSide = 256;               // nodes per side of the square
constexpr int kCodes = kSide * kSide;

// Codes of n gradients (N = -gradient / |gradient|): plain loops over lanes that vectorise.
// The octahedral map divides by |N|_1, so the gradient needs no normalising first.
inline void encode(const float* __restrict gx, const float* __restrict gy, const float* __restrict gz,
                   float min_gradient, int n, std::uint16_t* __restrict code) {
    constexpr float half = 0.5f * float(kSide - 1);
    for (int j = 0; j < n; ++j) {
        const float x = -gx[j], y = -gy[j], z = -gz[j];
        const float ax = x < 0.0f ? -x : x, ay = y < 0.0f ? -y : y, az = z < 0.0f ? -z : z;
        const float l1 = ax + ay + az;
        const float inv = 1.0f / (l1 > 0.0f ? l1 : 1.0f);
        float u = x * inv, v = y * inv;
        // |gradient| > min_gradient, tested on the gradient over its L1 norm (components in
        // [-1, 1]), so that no square overflows, whatever the data's range. A zero gradient
        // fails it (0 > r^2 never holds).
        const float w = z * inv, r = min_gradient * inv;
        const bool has_normal = u * u + v * v + w * w > r * r;
        // The lower half unfolds: (u, v) -> (1 - |v|, 1 - |u|) with u's and v's signs.
        const float au = u < 0.0f ? -u : u, av = v < 0.0f ? -v : v;
        const float fu = u < 0.0f ? av - 1.0f : 1.0f - av;
        const float fv = v < 0.0f ? au - 1.0f : 1.0f - au;
        const bool lower = z < 0.0f;
        u = lower ? fu : u;
        v = lower ? fv : v;
        // Nearest node; u, v are in [-1, 1] up to rounding, so clamp the indices.
        int qx = int(u * half + half + 0.5f), qy = int(v * half + half + 0.5f);
        qx = qx < 0 ? 0 : (qx > kSide - 1 ? kSide - 1 : qx);
        qy = qy < 0 ? 0 : (qy > kSide - 1 ? kSide - 1 : qy);
        int c = qy * kSide + qx;
        c = c == int(kNone) ? 0 : c;  // the reserved corner: the opposite one is the same N
        code[j] = std::uint16_t(has_normal ? c : int(kNone));
    }
}

// The unit normals of n codes (kNone decodes to (0, 0, -1), like the other corners; callers
// test for it), a loop over lanes that vectorises.
inline void decode(const std::uint16_t* __restrict code, int n, float* __restrict nx, float* __restrict ny,
                   float* __restrict nz) {
    constexpr float to_unit = 2.0f / float(kSide - 1);
    for (int j = 0; j < n; ++j) {
        const int c = code[j];
        const float u = float(c & (kSide - 1)) * to_unit - 1.0f;
        const float v = float(c >> 8) * to_unit - 1.0f;
        const float au = u < 0.0f ? -u : u, av = v < 0.0f ? -v : v;
        const float z = 1.0f - au - av;
        // Below the equator (z < 0) fold back: move each coordinate toward 0 by -z.
        const float t = z < 0.0f ? -z : 0.0f;
        const float x = u < 0.0f ? u + t : u - t;
        const float y = v < 0.0f ? v + t : v - t;
        const float inv = 1.0f / std::sqrt(x * x + y * y + z * z);
        nx[j] = x * inv;
        ny[j] = y * inv;
        nz[j] = z * inv;
    }
}

}  // namespace normal_code
}  // namespace vs
