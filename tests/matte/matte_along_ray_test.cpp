// The fast matte (polynomial falloff, per-ray terms, vectorised weights) against the exact matte.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/matte/matte.h"

namespace vs {
namespace {

TEST(SeedFalloffPolynomial, MatchesCosSquaredOverTheWholeRange) {
    double worst = 0.0;
    for (int i = 0; i <= 100000; ++i) {
        const double u = i / 100000.0;
        const double exact = seed_falloff(std::sqrt(u), 1.0);
        worst = std::max(worst, std::abs(double(seed_falloff_sq(float(u))) - exact));
    }
    EXPECT_LT(worst, 3e-7);
    EXPECT_EQ(seed_falloff_sq(0.0f), 1.0f);
    EXPECT_EQ(seed_falloff_sq(1.0f), 0.0f);
    EXPECT_EQ(seed_falloff_sq(7.0f), 0.0f);
    EXPECT_EQ(seed_falloff_sq(-1.0f), 1.0f);  // d^2 cannot be negative; rounding may make it so
    EXPECT_EQ(seed_falloff_sq(std::nanf("")), 0.0f);
    EXPECT_EQ(seed_falloff_sq(INFINITY), 0.0f);
}

// A matte with `seeds` and a cut, random rays through the box [0, 100]^3.
struct RandomMattes {
    std::mt19937 rng{1234};
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
    glm::dvec3 point() { return {uniform(0, 100), uniform(0, 100), uniform(0, 100)}; }
    glm::dvec3 direction() {
        glm::dvec3 d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        return glm::length(d) > 1e-3 ? glm::normalize(d) : glm::dvec3(0, 0, 1);
    }
    Matte matte(int seeds, bool selective) {
        Matte m;
        m.active = true;
        m.mn = 0.2;
        m.mx = 2.0;
        for (int k = 0; k < seeds; ++k) m.seeds.push_back({point(), k == 0 && seeds > 2 ? INFINITY : uniform(2, 40)});
        m.cut = true;
        m.cut_normal = direction();
        m.r_cut = uniform(0, 6);
        m.selective = selective;
        m.cut_lo = 20;
        m.cut_hi = 60;
        return m;
    }
};

TEST(MatteAlongRay, WeightsMatchTheExactMatteAndVanishOutsideTheSupport) {
    RandomMattes r;
    int positive = 0, outside = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int seeds = 1 + trial % 6;  // 5 and 6 exceed the inline terms: the fallback path
        const Matte m = r.matte(seeds, trial % 3 == 0);
        const Ray ray{r.point() - 150.0 * r.direction(), r.direction()};
        MatteAlongRay along;
        along.reset(m, ray);
        std::vector<std::pair<double, double>> supports;
        for (const Seed& s : m.seeds) {
            double a, b;
            if (!m.support(ray, s, a, b)) continue;
            along.add(s);
            supports.push_back({a, b});
        }
        constexpr int n = 16;
        for (double t0 = 0.0; t0 < 400.0; t0 += n * 1.7) {
            float t[n], v[n], b[n];
            for (int j = 0; j < n; ++j) {
                t[j] = float(t0 + 1.7 * j);
                v[j] = float(r.uniform(0, 100));
            }
            along.weights(t, v, n, b);
            for (int j = 0; j < n; ++j) {
                const double exact = m.weight(ray.origin + ray.dir * double(t[j]), double(v[j]));
                ASSERT_NEAR(b[j], exact, 2e-5) << "trial " << trial << " t " << t[j];
                ASSERT_NEAR(along.weight(t[j], v[j]), b[j], 1e-6);
                positive += b[j] > 0.0f;
                bool inside = false;
                for (const auto& [a, e] : supports) inside |= t[j] >= a - 1e-3 && t[j] <= e + 1e-3;
                if (!inside) {
                    ++outside;
                    ASSERT_EQ(exact, 0.0) << "B > 0 outside every seed's support, trial " << trial;
                    ASSERT_EQ(b[j], 0.0f);
                }
            }
        }
    }
    // Neither half of the test is vacuous.
    EXPECT_GT(positive, 2000);
    EXPECT_GT(outside, 2000);
}

TEST(MatteSupport, ACutNarrowsTheSphereToTheHalfSpaceBehindMinusRcut) {
    Matte m;
    m.active = true;
    m.cut = true;
    m.cut_normal = {0, 1, 0};
    m.r_cut = 2.0;
    const Seed seed{{0, 0, 0}, 10.0};
    const Ray along_normal{{0, -50, 0}, {0, 1, 0}};
    double a, b;
    ASSERT_TRUE(m.support(along_normal, seed, a, b));
    EXPECT_NEAR(a, 48.0, 1e-9);  // y = -2: r_cut in front of the plane
    EXPECT_NEAR(b, 60.0, 1e-9);  // y = +10: the back of the sphere
    const Ray parallel_in_front{{0, -5, -50}, {0, 0, 1}};
    EXPECT_FALSE(m.support(parallel_in_front, seed, a, b));
    m.selective = true;  // a selective cut keeps some values in front: the whole sphere
    ASSERT_TRUE(m.support(along_normal, seed, a, b));
    EXPECT_NEAR(a, 40.0, 1e-9);
}

}  // namespace
}  // namespace vs
