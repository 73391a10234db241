// On-the-fly gradients (GradientStorage::on_the_fly) against the exact reference fetch and the compact cells' stated bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>
#include <utility>

#include "core/io/phantoms.h"
#include "core/march/gradient_volume.h"
#include "core/util/memory_budget.h"
#include "test_support.h"
#include "core/volume/volume.h"
#include "core/volume/voxel_storage.h"

namespace vs {
namespace {

Volume random_volume(glm::ivec3 n, unsigned seed, bool integral, glm::dvec3 spacing = {1.0, 0.7, 2.0}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(-50.0f, 200.0f);
    std::vector<float> v(std::size_t(n.x) * n.y * n.z);
    for (float& x : v) x = integral ? std::round(value(rng)) : value(rng);
    return Volume(n.x, n.y, n.z, spacing, std::move(v), integral ? ScalarType::i16 : ScalarType::f32, "random");
}

// Float rounding of the on-the-fly blend: each corner's difference of two floats of magnitude
// at most m rounds by m * FLT_EPSILON, the lerps and the final scale by inv2h add a few such
// steps; 16 of them is a loose bound. For the value: the same without inv2h.
struct Rounding {
    double value, gradient;
    explicit Rounding(const Volume& v) {
        const double m = std::max(std::abs(double(v.range().min)), std::abs(double(v.range().max)));
        const glm::dvec3 inv2h = 0.5 / v.spacing();
        value = 16.0 * FLT_EPSILON * m;
        gradient = 16.0 * FLT_EPSILON * 2.0 * m * std::max({inv2h.x, inv2h.y, inv2h.z});
    }
};

// Points over the box and a little beyond it (clamped), some exactly on voxels and borders.
std::vector<glm::vec3> points(const Volume& v, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-0.2f, 1.2f);
    const glm::vec3 hi = glm::vec3(v.dims()) - 1.0f;
    std::vector<glm::vec3> out;
    for (int i = 0; i < count; ++i) out.emplace_back(u(rng) * hi.x, u(rng) * hi.y, u(rng) * hi.z);
    out.push_back(glm::vec3(0.0f));
    out.push_back(hi);
    out.push_back(glm::vec3(hi.x, 0.0f, hi.z * 0.5f));
    out.push_back(glm::vec3(1.0f, std::min(1.0f, hi.y), hi.z - 1.0f));
    return out;
}

// On the fly against the exact reference (double) within float rounding, and against the
// cells within the cells' stated quantisation bounds plus the same rounding, both ways
// through sample<float> and through sample_lanes.
void expect_on_the_fly_exact(const Volume& volume, GradientMethod method) {
    const GradientVolume cells(volume, method, GradientStorage::cells);
    const GradientVolume fly(volume, method, GradientStorage::on_the_fly);
    ASSERT_EQ(fly.storage(), GradientStorage::on_the_fly);
    EXPECT_EQ(fly.bytes(), 0u);
    const Rounding r(volume);
    const CellQuantisation& q = cells.quantisation();
    const std::vector<glm::vec3> ps = points(volume, 300, 11);
    for (std::size_t p0 = 0; p0 < ps.size(); p0 += GradientVolume::kLanes) {
        const int n = int(std::min<std::size_t>(GradientVolume::kLanes, ps.size() - p0));
        float qx[GradientVolume::kLanes], qy[GradientVolume::kLanes], qz[GradientVolume::kLanes];
        for (int j = 0; j < n; ++j) qx[j] = ps[p0 + j].x, qy[j] = ps[p0 + j].y, qz[j] = ps[p0 + j].z;
        float v[GradientVolume::kLanes], gx[GradientVolume::kLanes], gy[GradientVolume::kLanes], gz[GradientVolume::kLanes];
        fly.sample_lanes(qx, qy, qz, n, v, gx, gy, gz);
        for (int j = 0; j < n; ++j) {
            const glm::vec3 p = ps[p0 + j];
            const glm::dvec4 exact = fly.sample<double>(glm::dvec3(p));
            const glm::vec4 one = fly.sample<float>(p), lanes(v[j], gx[j], gy[j], gz[j]), c = cells.sample<float>(p);
            for (int k = 0; k < 4; ++k) {
                const double tol = k == 0 ? r.value : r.gradient;
                const double bound = k == 0 ? q.value_bound() : q.gradient_bound();
                EXPECT_NEAR(one[k], exact[k], tol) << "component " << k << " at " << p.x << " " << p.y << " " << p.z;
                EXPECT_NEAR(lanes[k], exact[k], tol) << "lane, component " << k << " at " << p.x << " " << p.y << " " << p.z;
                // The cells' own float rounding is of the same size as ours.
                EXPECT_NEAR(one[k], c[k], bound + 2.0 * tol) << "against cells, component " << k;
            }
        }
    }
}

TEST(GradientOnTheFly, MatchesTheExactFetchAndTheCells) {
    for (const GradientMethod m : {GradientMethod::central, GradientMethod::sobel}) {
        SCOPED_TRACE(m == GradientMethod::sobel ? "sobel" : "central");
        expect_on_the_fly_exact(random_volume({9, 7, 6}, 1, false), m);
        expect_on_the_fly_exact(random_volume({12, 10, 8}, 2, true), m);
        expect_on_the_fly_exact(*make_marschner_lobb_phantom({24, 24, 24}), m);
    }
}

// A volume of T over most of T's range (so signed types have negative voxels and the widening's
// sign matters), stored at its own width, and the same values as floats.
template <class T>
std::pair<Volume, Volume> typed_and_float(glm::ivec3 n, unsigned seed) {
    Volume typed = testing::random_typed_volume<T>(n, seed);
    std::vector<float> floats = typed.voxels().to_floats();
    Volume as_floats(n.x, n.y, n.z, typed.spacing(), std::move(floats), ScalarType::f32, "floats");
    return {std::move(typed), std::move(as_floats)};
}

template <class T>
void expect_every_type_exact() {
    for (const glm::ivec3 n : {glm::ivec3(9, 8, 7), glm::ivec3(1, 1, 6), glm::ivec3(2, 2, 2)}) {
        const auto [typed, floats] = typed_and_float<T>(n, 9);
        SCOPED_TRACE(::testing::Message() << storage_type_name(typed.voxels().type()) << " " << n.x << "x" << n.y << "x" << n.z);
        expect_on_the_fly_exact(typed, GradientMethod::central);
        expect_on_the_fly_exact(typed, GradientMethod::sobel);
        // Widening is exact, so the kernel for T computes what the float kernel computes; the two
        // instantiations may still round differently (the compiler is free to, for instance by
        // fusing a multiply-add in one and not the other; in the sanitizer build they differed in
        // the last bit), so they agree within twice the rounding each has against the exact blend.
        const GradientVolume a(typed, GradientMethod::central, GradientStorage::on_the_fly);
        const GradientVolume b(floats, GradientMethod::central, GradientStorage::on_the_fly);
        const Rounding r(floats);
        for (const glm::vec3 p : points(typed, 200, 12)) {
            const glm::vec4 sa = a.sample<float>(p), sb = b.sample<float>(p);
            for (int k = 0; k < 4; ++k)
                ASSERT_NEAR(sa[k], sb[k], 2.0 * (k == 0 ? r.value : r.gradient))
                    << "component " << k << " at " << p.x << " " << p.y << " " << p.z;
        }
    }
}

TEST(GradientOnTheFly, EveryStorageType) {
    expect_every_type_exact<std::uint8_t>();
    expect_every_type_exact<std::int8_t>();
    expect_every_type_exact<std::uint16_t>();
    expect_every_type_exact<std::int16_t>();
    expect_every_type_exact<float>();
}

TEST(GradientOnTheFly, ThinAndTinyVolumes) {
    for (const GradientMethod m : {GradientMethod::central, GradientMethod::sobel}) {
        SCOPED_TRACE(m == GradientMethod::sobel ? "sobel" : "central");
        for (const glm::ivec3 n : {glm::ivec3(1, 1, 9), glm::ivec3(9, 1, 1), glm::ivec3(2, 2, 2), glm::ivec3(1, 1, 1),
                                   glm::ivec3(3, 3, 3), glm::ivec3(4, 4, 4), glm::ivec3(5, 2, 7), glm::ivec3(4, 1, 5)}) {
            SCOPED_TRACE(::testing::Message() << n.x << "x" << n.y << "x" << n.z);
            expect_on_the_fly_exact(random_volume(n, 3, false), m);
        }
    }
}

TEST(GradientOnTheFly, LinearFieldHasItsExactGradientInside) {
    // v = 3x - 2y + 5z in world units: central differences are exact, so away from the borders
    // every sample's gradient is (3, -2, 5) up to float rounding.
    const glm::ivec3 n(10, 9, 8);
    const glm::dvec3 h(0.5, 1.5, 1.0);
    std::vector<float> data(std::size_t(n.x) * n.y * n.z);
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i)
                data[(std::size_t(k) * n.y + j) * n.x + i] = float(3.0 * i * h.x - 2.0 * j * h.y + 5.0 * k * h.z);
    const Volume volume(n.x, n.y, n.z, h, std::move(data), ScalarType::f32, "linear");
    const GradientVolume fly(volume, GradientMethod::central, GradientStorage::on_the_fly);
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int t = 0; t < 200; ++t) {
        const glm::vec3 p(1.0f + u(rng) * float(n.x - 3), 1.0f + u(rng) * float(n.y - 3), 1.0f + u(rng) * float(n.z - 3));
        const glm::vec4 s = fly.sample<float>(p);
        EXPECT_NEAR(s.y, 3.0, 1e-4);
        EXPECT_NEAR(s.z, -2.0, 1e-4);
        EXPECT_NEAR(s.w, 5.0, 1e-4);
        EXPECT_NEAR(s.x, 3.0 * p.x * h.x - 2.0 * p.y * h.y + 5.0 * p.z * h.z, 1e-4);
    }
}

TEST(GradientStorage, AutomaticKeepsCellsExactlyWhenTheyFit) {
    const Volume volume = random_volume({4, 4, 4}, 5, false);
    const GradientStorage chosen = GradientVolume(volume, GradientMethod::central, GradientStorage::automatic).storage();
    EXPECT_EQ(chosen, gradient_cells_fit(volume.voxel_count(), available_memory_bytes()) ? GradientStorage::cells
                                                                                          : GradientStorage::on_the_fly);
    EXPECT_EQ(GradientVolume::resolve_storage(GradientStorage::automatic, std::uint64_t(1) << 29),
              GradientStorage::on_the_fly);  // 4 GiB of cells is over the 2 GiB limit on any machine
    EXPECT_EQ(GradientVolume::resolve_storage(GradientStorage::cells, std::uint64_t(1) << 33), GradientStorage::cells);
}

TEST(GradientStorage, CellsFitRule) {
    const std::uint64_t limit = (std::uint64_t(2) << 30) / 8;  // voxels in 2 GiB of cells
    EXPECT_TRUE(gradient_cells_fit(limit, std::nullopt));
    EXPECT_FALSE(gradient_cells_fit(limit + 1, std::nullopt));
    EXPECT_TRUE(gradient_cells_fit(1000, std::uint64_t(32000)));
    EXPECT_FALSE(gradient_cells_fit(1000, std::uint64_t(31999)));
    EXPECT_FALSE(gradient_cells_fit(limit + 1, std::uint64_t(1) << 40));
    EXPECT_FALSE(gradient_cells_fit(std::numeric_limits<std::uint64_t>::max(), std::nullopt));
    EXPECT_TRUE(gradient_cells_fit(0, std::uint64_t(0)));
}

}  // namespace
}  // namespace vs
