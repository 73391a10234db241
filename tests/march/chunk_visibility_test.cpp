// ChunkVisibility against the walk's own test, chunk by chunk: which chunks a walk may pass over.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "core/march/chunk_visibility.h"

namespace vs {

#if defined(__AVX2__) && defined(__FMA__)
namespace {

// Opaque only in a band in the middle of [0, 1] and at the top end.
ClassificationTable banded_table() {
    ColourMapSettings c{ColourKeys{{0, {1, 1, 1}}}, ColourSpace::rgb};
    OpacityMapSettings o{OpacityPoints{{0, 0}, {0.40, 0}, {0.45, 0.7}, {0.5, 0}, {0.995, 0}, {1, 1}},
                         OpacityInterpolation::linear};
    return ClassificationTable(c, o, {0, 1});
}

TEST(ChunkVisibility, MarksExactlyTheChunksTheWalksTestFindsVisibleOrThatReachSeedMaps) {
    const ClassificationTable table = banded_table();
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    // Rays of every length up to 90 chunks (so windows end at the ray, mid-group, and go on).
    std::vector<RayGeometry> rays;
    for (std::uint32_t n = 1; n <= 90; ++n) rays.push_back(RayGeometry{0.0f, 1.0f, 0.0f, n * 32});
    SampleCache cache;
    cache.allocate(rays, int(rays.size()), 1, 1, 16, ValueRange{0.0f, 1.0f});
    SampleCache::QuantisedChunk taken{};
    int visible = 0, passed = 0;
    for (std::size_t r = 0; r < rays.size(); ++r) {
        // Entries for most of the ray: ranges narrow and wide, some sampled, some range only.
        const std::uint32_t known = std::uint32_t(r + 1) - std::uint32_t(r % 3 == 0 ? 0 : (r + 1) / 3);
        for (std::uint32_t c = 0; c < known; ++c) {
            const float a = u(rng), w = u(rng) < 0.5f ? 0.02f * u(rng) : u(rng);
            cache.add_unsampled(r, a, std::min(1.0f, a + w));
            if (c % 4 == 1) {
                const ChunkEntry e = cache.entry(r, c);
                for (int j = 0; j < 32; ++j) taken.value[j] = j % 2 ? e.min : e.max, taken.code[j] = 0;
                taken.min = e.min, taken.max = e.max, taken.n = 32;
                cache.store_chunk(r, c, taken);
            }
        }
        for (int trial = 0; trial < 6; ++trial) {
            const std::uint32_t first = known ? std::uint32_t(rng() % known) : 0;
            const std::uint32_t count = 8 * (1 + std::uint32_t(rng() % 8));
            const bool maps = trial % 2 == 1;
            const std::uint32_t m0 = maps ? std::uint32_t(rng() % (known + 2)) : 0;
            const std::uint32_t m1 = maps ? m0 + std::uint32_t(rng() % 5) : 0;
            const ChunkVisibility w = ChunkVisibility::of(cache, r, first, count, table, m0, m1);
            ASSERT_EQ(w.first, first);
            ASSERT_EQ(w.end, std::min(first + count, known));
            for (std::uint32_t c = w.first; c < w.end; ++c) {
                const ChunkEntry& e = cache.entry(r, c);
                const bool want = !table.transparent_between(cache.decode(e.min), cache.decode(e.max)) ||
                                  (c >= m0 && c < m1);
                ASSERT_EQ((w.bits >> (c - w.first) & 1) != 0, want) << "ray " << r << " chunk " << c;
                // next() lands on the first marked chunk at or after c.
                std::uint32_t v = c;
                while (v < w.end && !(w.bits >> (v - w.first) & 1)) ++v;
                ASSERT_EQ(w.next(c), v);
                visible += want ? 1 : 0;
                passed += want ? 0 : 1;
            }
            if (w.end - w.first < 64) {
                ASSERT_EQ(w.bits >> (w.end - w.first), 0u) << "no bits past the window";
            }
        }
    }
    EXPECT_GT(visible, 500);
    EXPECT_GT(passed, 500);
}

}  // namespace
#endif

}  // namespace vs
