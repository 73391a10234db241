// The compact cells against the exact double fetch, within CellQuantisation's stated bounds, for every source type and shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/march/gradient_operator.h"
#include "core/march/gradient_volume.h"
#include "core/volume/volume.h"

namespace vs {
namespace {

// Random values drawn as the source type would hold them: integers of the type's whole range
// for the integer types, floats (rounded through double for f64) otherwise.
Volume typed_volume(ScalarType type, glm::ivec3 n, double lo, double hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<float> v(std::size_t(n.x) * n.y * n.z);
    const bool integer = type != ScalarType::f32 && type != ScalarType::f64;
    for (float& x : v) x = float(integer ? std::round(u(rng)) : u(rng));
    // Both ends of the range present, so the span is the type's.
    v.front() = float(lo);
    v.back() = float(hi);
    return Volume(n.x, n.y, n.z, glm::dvec3(1.0, 0.7, 2.0), std::move(v), type, scalar_type_name(type));
}

// Float rounding on top of the stated bound: the blend and the dequantisation each round at
// float precision relative to the magnitudes involved.
double rounding(double magnitude) { return 4e-7 * magnitude; }

// sample<float> (the cells) against sample<double> (the operator on the volume's floats, in
// double) at voxel centres, random points and points outside the box, both gradient methods.
void expect_within_bounds(const Volume& volume, const std::string& what) {
    for (GradientMethod method : {GradientMethod::central, GradientMethod::sobel}) {
        const GradientVolume grad(volume, method);
        const CellQuantisation& q = grad.quantisation();
        const double vmag = std::max(std::abs(volume.range().min), std::abs(volume.range().max));
        const double gmag = double(q.gradient_scale) * CellQuantisation::kGradientSteps;
        const double vtol = q.value_bound() + rounding(vmag), gtol = q.gradient_bound() + rounding(gmag);
        auto check = [&](glm::vec3 p) {
            const glm::vec4 fast = grad.sample<float>(p);
            const glm::dvec4 exact = grad.sample<double>(glm::dvec3(p));
            const std::string at = what + (method == GradientMethod::sobel ? " sobel" : " central") + " at (" +
                                   std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")";
            EXPECT_NEAR(fast.x, exact.x, vtol) << at;
            EXPECT_NEAR(fast.y, exact.y, gtol) << at;
            EXPECT_NEAR(fast.z, exact.z, gtol) << at;
            EXPECT_NEAR(fast.w, exact.w, gtol) << at;
        };
        const glm::ivec3 n = volume.dims();
        for (int k = 0; k < n.z; k += std::max(1, n.z / 5))
            for (int j = 0; j < n.y; j += std::max(1, n.y / 5))
                for (int i = 0; i < n.x; i += std::max(1, n.x / 5)) {
                    check(glm::vec3(i, j, k));
                    // At a voxel centre the value is the voxel's, exactly when the cells are exact.
                    if (q.value_exact) {
                        EXPECT_EQ(grad.sample<float>(glm::vec3(i, j, k)).x, volume.at(i, j, k))
                            << what << " voxel " << i << "," << j << "," << k;
                    }
                }
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> u(-0.2f, 1.2f);
        const glm::vec3 hi = glm::vec3(n - 1);
        for (int s = 0; s < 300; ++s) check(glm::vec3(u(rng), u(rng), u(rng)) * hi);
    }
}

TEST(CompactCells, EveryIntegerTypeIsExactWithinItsRange) {
    const glm::ivec3 n(7, 6, 5);
    const struct {
        ScalarType type;
        double lo, hi;
    } cases[] = {{ScalarType::u8, 0, 255}, {ScalarType::i8, -128, 127}, {ScalarType::u16, 0, 65535},
                 {ScalarType::i16, -32768, 32767}, {ScalarType::u16, 1000, 1400}, {ScalarType::i32, -70000, -4465}};
    for (const auto& c : cases) {
        const Volume volume = typed_volume(c.type, n, c.lo, c.hi, 3);
        const GradientVolume grad(volume, GradientMethod::central);
        EXPECT_TRUE(grad.quantisation().value_exact) << scalar_type_name(c.type) << " [" << c.lo << ", " << c.hi << "]";
        EXPECT_EQ(grad.quantisation().value_bound(), 0.0);
        expect_within_bounds(volume, scalar_type_name(c.type));
    }
}

TEST(CompactCells, WiderOrFractionalDataIsQuantisedToTheStatedBound) {
    const glm::ivec3 n(9, 5, 6);
    const struct {
        ScalarType type;
        double lo, hi;
    } cases[] = {{ScalarType::f32, 0.0, 1.0}, {ScalarType::f32, -3.0e6, 4.0e7}, {ScalarType::f64, -0.25, 0.125},
                 {ScalarType::i32, -100000, 100000}};
    for (const auto& c : cases) {
        const Volume volume = typed_volume(c.type, n, c.lo, c.hi, 5);
        const GradientVolume grad(volume, GradientMethod::central);
        const CellQuantisation& q = grad.quantisation();
        EXPECT_FALSE(q.value_exact) << scalar_type_name(c.type);
        // The bound is half a step of 1/65535 of the range: the sample cache's own resolution.
        EXPECT_NEAR(q.value_bound(), 0.5 * (double(volume.range().max) - volume.range().min) / 65535.0,
                    1e-6 * q.value_bound());
        expect_within_bounds(volume, scalar_type_name(c.type));
    }
}

TEST(CompactCells, BordersAndSmallShapes) {
    for (glm::ivec3 n : {glm::ivec3(1, 1, 9), glm::ivec3(9, 1, 1), glm::ivec3(1, 6, 1), glm::ivec3(2, 2, 2),
                         glm::ivec3(1, 1, 1), glm::ivec3(3, 5, 7), glm::ivec3(2, 1, 3)}) {
        const std::string what = std::to_string(n.x) + "x" + std::to_string(n.y) + "x" + std::to_string(n.z);
        expect_within_bounds(typed_volume(ScalarType::i16, n, -500, 3000, 7), what + " i16");
        expect_within_bounds(typed_volume(ScalarType::f32, n, -1.0, 2.0, 8), what + " f32");
    }
}

// A linear ramp v = a.x in world units: both operators are exact on it, one-sided borders too,
// so the exact fetch is the ramp and its constant gradient, and the cells are within bounds.
TEST(CompactCells, LinearRampHasItsAnalyticGradient) {
    const glm::ivec3 n(6, 5, 4);
    const glm::dvec3 sp(1.0, 0.7, 2.0), a(3.0, -2.0, 0.5);
    std::vector<float> v;
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) v.push_back(float(a.x * i * sp.x + a.y * j * sp.y + a.z * k * sp.z));
    const Volume volume(n.x, n.y, n.z, sp, std::move(v), ScalarType::f32, "ramp");
    for (GradientMethod method : {GradientMethod::central, GradientMethod::sobel}) {
        const GradientVolume grad(volume, method);
        const double gtol = grad.quantisation().gradient_bound() + 1e-6;
        for (glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(5, 4, 3), glm::dvec3(2.3, 0.6, 1.7), glm::dvec3(4.9, 3.2, 0.1)}) {
            const glm::dvec4 exact = grad.sample<double>(p);
            EXPECT_NEAR(exact.x, glm::dot(a, p * sp), 1e-5);
            EXPECT_NEAR(exact.y, a.x, 1e-5);  // the values are floats
            EXPECT_NEAR(exact.z, a.y, 1e-5);  // the values are floats
            EXPECT_NEAR(exact.w, a.z, 1e-5);  // the values are floats
            const glm::vec4 fast = grad.sample<float>(glm::vec3(p));
            EXPECT_NEAR(fast.y, a.x, gtol);
            EXPECT_NEAR(fast.z, a.y, gtol);
            EXPECT_NEAR(fast.w, a.z, gtol);
        }
    }
}

// The reference fetch is the trilinear blend of the operator at the eight corners, in double,
// inside (where it reads a 4^3 block once) and at the borders alike.
TEST(CompactCells, ReferenceFetchIsTheOperatorBlended) {
    const Volume volume = typed_volume(ScalarType::f32, glm::ivec3(7, 6, 5), -3.0, 9.0, 13);
    for (GradientMethod method : {GradientMethod::central, GradientMethod::sobel}) {
        const GradientVolume grad(volume, method);
        const GradientOperator op(volume, method);
        std::mt19937 rng(17);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const glm::dvec3 hi = glm::dvec3(volume.dims() - 1);
        for (int s = 0; s < 400; ++s) {
            const glm::dvec3 p = glm::dvec3(u(rng), u(rng), u(rng)) * hi;
            const glm::ivec3 i0 = glm::min(glm::ivec3(p), volume.dims() - 2);
            const glm::dvec3 f = p - glm::dvec3(i0);
            glm::dvec4 expected(0.0);
            for (int c = 0; c < 8; ++c) {
                const glm::ivec3 d(c & 1, (c >> 1) & 1, c >> 2);
                const double w = (d.x ? f.x : 1 - f.x) * (d.y ? f.y : 1 - f.y) * (d.z ? f.z : 1 - f.z);
                const glm::ivec3 q = i0 + d;
                expected += w * op.cell(q.x, q.y, q.z);
            }
            const glm::dvec4 got = grad.sample<double>(p);
            for (int a = 0; a < 4; ++a) EXPECT_NEAR(got[a], expected[a], 1e-12 * (1.0 + std::abs(expected[a]))) << a;
        }
    }
}

TEST(CompactCells, ConstantVolumesHaveTheirValueAndNoGradient) {
    for (float c : {0.0f, 0.3f, -1234.5f, 70000.0f}) {
        const Volume volume(4, 3, 5, glm::dvec3(1.0), std::vector<float>(60, c), ScalarType::f32, "constant");
        for (GradientMethod method : {GradientMethod::central, GradientMethod::sobel}) {
            const GradientVolume grad(volume, method);
            EXPECT_TRUE(grad.quantisation().value_exact);
            for (glm::vec3 p : {glm::vec3(0.0f), glm::vec3(1.5f, 0.25f, 3.9f), glm::vec3(3, 2, 4)}) {
                const glm::vec4 s = grad.sample<float>(p);
                EXPECT_EQ(s.x, c);
                EXPECT_EQ(s.y, 0.0f);
                EXPECT_EQ(s.z, 0.0f);
                EXPECT_EQ(s.w, 0.0f);
            }
        }
    }
}

}  // namespace
}  // namespace vs
