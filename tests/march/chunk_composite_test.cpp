// ChunkLanes::composite (the vectorised scan for full chunks, the four runs otherwise) against the plain recurrence in double.
#include <random>

#include <gtest/gtest.h>

#include "core/march/chunk_lanes.h"

namespace vs {
namespace {

// colour += trans * c; trans *= keep, sample by sample, in double: the definition.
ChunkComposite recurrence(const ChunkLanes& l) {
    double c[3] = {0, 0, 0}, t = 1.0;
    for (int j = 0; j < l.n; ++j) {
        c[0] += t * l.r[j];
        c[1] += t * l.g[j];
        c[2] += t * l.b[j];
        t *= l.keep[j];
    }
    return {glm::vec3(float(c[0]), float(c[1]), float(c[2])), float(t)};
}

// A chunk of n samples with opacities in [0, max_alpha] and premultiplied colours below them.
ChunkLanes random_chunk(std::mt19937& rng, int n, float max_alpha) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    ChunkLanes l;
    l.n = n;
    for (int j = 0; j < ChunkLanes::kMax; ++j) {
        const float alpha = max_alpha * u(rng);
        l.r[j] = alpha * u(rng);
        l.g[j] = alpha * u(rng);
        l.b[j] = alpha * u(rng);
        l.keep[j] = 1.0f - alpha;
    }
    return l;
}

void expect_near(const ChunkComposite& got, const ChunkComposite& want) {
    EXPECT_NEAR(got.colour.x, want.colour.x, 4e-6f);
    EXPECT_NEAR(got.colour.y, want.colour.y, 4e-6f);
    EXPECT_NEAR(got.colour.z, want.colour.z, 4e-6f);
    EXPECT_NEAR(got.trans, want.trans, 4e-6f);
}

TEST(ChunkComposite, FullAndPartialChunksEqualTheRecurrence) {
    std::mt19937 rng(19);
    for (int trial = 0; trial < 400; ++trial) {
        // Full chunks (the scan) most often, every partial length (the runs) too.
        const int n = trial % 4 == 0 ? 1 + trial / 4 % ChunkLanes::kMax : ChunkLanes::kMax;
        const float max_alpha = trial % 3 == 0 ? 0.02f : (trial % 3 == 1 ? 0.3f : 1.0f);
        const ChunkLanes l = random_chunk(rng, n, max_alpha);
        SCOPED_TRACE(testing::Message() << "trial " << trial << ", n " << n);
        expect_near(l.composite(), recurrence(l));
    }
}

// Each sample of the full chunk in turn made opaque: what lies behind it adds exactly nothing
// and the chunk leaves no transmittance (a scan that shifted by a lane too few or too many
// would let one sample through or lose the opaque one's colour).
TEST(ChunkComposite, AnOpaqueSampleHidesEverythingBehindIt) {
    std::mt19937 rng(15);
    for (int k = 0; k < ChunkLanes::kMax; ++k) {
        ChunkLanes l = random_chunk(rng, ChunkLanes::kMax, 0.2f);
        l.keep[k] = 0.0f;
        l.r[k] = 0.5f;
        for (int j = k + 1; j < ChunkLanes::kMax; ++j) l.r[j] = l.g[j] = l.b[j] = 1.0f;  // must not show
        const ChunkComposite cc = l.composite();
        SCOPED_TRACE(testing::Message() << "opaque sample " << k);
        EXPECT_EQ(cc.trans, 0.0f);
        expect_near(cc, recurrence(l));
    }
}

// Fully transparent samples (keep 1, no colour) are the identity: c + 0 t, t x 1.
TEST(ChunkComposite, TransparentChunkIsTheIdentity) {
    ChunkLanes l;
    l.n = ChunkLanes::kMax;
    for (int j = 0; j < ChunkLanes::kMax; ++j) l.r[j] = l.g[j] = l.b[j] = 0.0f, l.keep[j] = 1.0f;
    const ChunkComposite cc = l.composite();
    EXPECT_EQ(cc.colour, glm::vec3(0.0f));
    EXPECT_EQ(cc.trans, 1.0f);
}

}  // namespace
}  // namespace vs
