// lanes::table_rows (hand-written vector paths) against the lerp of rows written out per sample, bit for bit.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/march/lane_tables.h"

namespace vs {
namespace {

constexpr int kSize = ClassificationTable::kSize;
constexpr int kMax = int(SampleCache::kChunk);

// a + (b - a) t as the kernels round it: one FMA where the target has one.
float lerp_as_kernels(float a, float b, float t) {
#if defined(__FMA__)
    return std::fma(b - a, t, a);
#else
    return a + (b - a) * t;
#endif
}

// Row i and fraction of value v as table_rows documents them: x = (v - lo) scale clamped to
// [0, kSize - 1] (NaN to 0), i = min(floor x, kSize - 2), f = x - i.
void row_of(float v, float lo, float scale, int& i, float& f) {
    float x = (v - lo) * scale;
    if (!(x > 0.0f)) x = 0.0f;
    if (x > float(kSize - 1)) x = float(kSize - 1);
    i = std::min(int(x), kSize - 2);
    f = x - float(i);
}

TEST(TableRows, EqualsTheLerpOfRowsForEveryChunkLength) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> entry(0.0f, 1.0f);
    std::vector<float> rows(std::size_t(kSize) * 4);
    for (float& x : rows) x = entry(rng);
    const float lo = -2.0f, scale = float(kSize - 1) / 7.0f;  // values in [-2, 5] span the table
    // Mostly inside the table, some below and above it, NaN, and both ends exactly.
    std::uniform_real_distribution<float> inside(-2.0f, 5.0f), outside(-10.0f, 12.0f);
    for (int trial = 0; trial < 400; ++trial) {
        const int n = 1 + trial % kMax;  // the groups of 8, of 4 and the scalar tail
        alignas(64) float value[kMax], r[kMax], g[kMax], b[kMax], a[kMax];
        for (int j = 0; j < n; ++j) value[j] = trial % 5 == 0 ? outside(rng) : inside(rng);
        if (n > 3) {
            value[0] = std::numeric_limits<float>::quiet_NaN();
            value[1] = lo;
            value[2] = 5.0f;
        }
        lanes::table_rows(value, rows.data(), lo, scale, r, g, b, a, n);
        for (int j = 0; j < n; ++j) {
            int i;
            float f;
            row_of(value[j], lo, scale, i, f);
            const float* p = rows.data() + 4 * i;
            const float want[4] = {lerp_as_kernels(p[0], p[4], f), lerp_as_kernels(p[1], p[5], f),
                                   lerp_as_kernels(p[2], p[6], f), lerp_as_kernels(p[3], p[7], f)};
            const float got[4] = {r[j], g[j], b[j], a[j]};
            ASSERT_EQ(std::memcmp(want, got, sizeof want), 0)
                << "n " << n << ", sample " << j << ", value " << value[j] << ": (" << got[0] << ", " << got[1]
                << ", " << got[2] << ", " << got[3] << ") against (" << want[0] << ", " << want[1] << ", " << want[2]
                << ", " << want[3] << ")";
        }
    }
}

TEST(TableRows, ClampsToTheTableEnds) {
    std::vector<float> rows(std::size_t(kSize) * 4);
    for (int i = 0; i < kSize; ++i)
        for (int c = 0; c < 4; ++c) rows[std::size_t(4 * i + c)] = float(i) + 0.25f * float(c);
    alignas(64) float value[kMax], r[kMax], g[kMax], b[kMax], a[kMax];
    for (int j = 0; j < kMax; ++j) value[j] = j % 2 ? 1e30f : -1e30f;
    value[5] = std::numeric_limits<float>::quiet_NaN();
    lanes::table_rows(value, rows.data(), 0.0f, 1.0f, r, g, b, a, kMax);
    for (int j = 0; j < kMax; ++j) {
        const float first = j % 2 && j != 5 ? float(kSize - 1) : 0.0f;  // NaN reads row 0
        EXPECT_EQ(r[j], first) << j;
        EXPECT_EQ(a[j], first + 0.75f) << j;
    }
}

}  // namespace
}  // namespace vs
