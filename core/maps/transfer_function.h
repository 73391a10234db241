// Colour and opacity maps as functions of the data value, and the lookup table the renderer uses.
#pragma once

#include <algorithm>

#include <vector>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/maps/map_settings.h"
#include "core/volume/volume.h"

namespace vs {

glm::dvec3 linear_srgb_to_oklab(glm::dvec3 rgb);
glm::dvec3 oklab_to_linear_srgb(glm::dvec3 lab);

// Piecewise interpolation between colour keys, in RGB or Oklab; constant beyond the ends.
class ColourFunction {
public:
    // Keys are sorted by value; of keys sharing a value the last one wins. Empty keys give a
    // grey ramp over `range`. A preset stands instead of the keys, placed onto `range`
    // (core/maps/map_resolve.h); likewise a preset or template for OpacityFunction.
    ColourFunction(const ColourMapSettings& settings, ValueRange range);
    glm::dvec3 operator()(double value) const;
    const std::vector<ColourKey>& keys() const { return keys_; }

private:
    std::vector<ColourKey> keys_;
    ColourSpace space_;
};

// Opacity per voxel step as a function of value: linear, or monotone cubic (Fritsch-Carlson),
// which never leaves the [min, max] of the two neighbouring points; always within [0, 1].
class OpacityFunction {
public:
    OpacityFunction(const OpacityMapSettings& settings, ValueRange range);
    double operator()(double value) const;
    const std::vector<OpacityPoint>& points() const { return points_; }

private:
    std::vector<OpacityPoint> points_;
    std::vector<double> slopes_;  // monotone-cubic tangents at the points
    OpacityInterpolation interpolation_;
};

// Colour and opacity tabulated at kSize evenly spaced values over the volume's range and read
// with linear interpolation: one table serves fresh renders (exact V) and re-composites
// (dequantised V), so both classify identically.
class ClassificationTable {
public:
    static constexpr int kSize = 4096;
    ClassificationTable(const ColourFunction& colour, const OpacityFunction& opacity,
                        ValueRange range);
    ClassificationTable(const ColourMapSettings& colour, const OpacityMapSettings& opacity, ValueRange range);

    // rgb in .xyz, opacity per voxel step in .w.
    glm::vec4 lookup(float value) const {
        float x = (value - min_) * scale_;
        x = x < 0.0f ? 0.0f : (x > float(kSize - 1) ? float(kSize - 1) : x);
        const int i = int(x);
        const int j = i + 1 < kSize ? i + 1 : i;
        const float f = x - float(i);
        return entries_[i] + (entries_[j] - entries_[i]) * f;
    }
    // The entries as kSize x (r, g, b, opacity) floats, and value -> continuous index, for
    // loops that look up many samples at once (see chunk_lanes.h).
    const float* raw() const { return &entries_[0].x; }
    float index_min() const { return min_; }
    float index_scale() const { return scale_; }
    // True when every value in [lo, hi] classifies to zero opacity (empty-space skipping).
    // lookup() interpolates between neighbours, so the entries tested are widened by one on
    // each side: from index(lo) - 1 to index(hi) + 2, within the table.
    bool transparent_between(float lo, float hi) const {
        // The widened indices are clamped as floats and then truncated, which gives the same
        // integers as clamping the truncated index (a NaN clamps to the low end, as INT_MIN
        // did), with no branch: every walk tests every chunk it meets here, and the integer
        // clamps compiled to branches that mispredicted wherever ranges reach the table's ends.
        auto clamped = [](float x, float low, float high) {
            x = x > low ? x : low;
            return x < high ? x : high;
        };
        const int a = int(clamped((lo - min_) * scale_, 1.0f, float(kSize - 1))) - 1;
        const int b = int(clamped((hi - min_) * scale_, 0.0f, float(kSize - 3))) + 2;
        return opaque_prefix_[std::size_t(b) + 1] - opaque_prefix_[std::size_t(a)] == 0;
    }
#if defined(__AVX2__)
    // transparent_between for eight ranges at once, as a mask of the lanes it holds for (bit j:
    // lane j). The same arithmetic: max_ps(x, low) is x > low ? x : low, NaN included, and
    // min_ps likewise, so every lane answers as the scalar test does.
    int transparent_between_eight(__m256 lo, __m256 hi) const {
        const __m256 m = _mm256_set1_ps(min_), s = _mm256_set1_ps(scale_);
        auto clamped = [](__m256 x, float low, float high) {
            return _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(low)), _mm256_set1_ps(high));
        };
        const __m256i a = _mm256_sub_epi32(
            _mm256_cvttps_epi32(clamped(_mm256_mul_ps(_mm256_sub_ps(lo, m), s), 1.0f, float(kSize - 1))),
            _mm256_set1_epi32(1));
        const __m256i b1 = _mm256_add_epi32(
            _mm256_cvttps_epi32(clamped(_mm256_mul_ps(_mm256_sub_ps(hi, m), s), 0.0f, float(kSize - 3))),
            _mm256_set1_epi32(3));
        const int* prefix = opaque_prefix_.data();
        const __m256i opaque = _mm256_sub_epi32(_mm256_i32gather_epi32(prefix, b1, 4), _mm256_i32gather_epi32(prefix, a, 4));
        return _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(opaque, _mm256_setzero_si256())));
    }
#endif
    // Counts `other`'s opaque entries as this table's for transparent_between (the entries
    // themselves stay): the test then holds only where both tables are transparent. Both
    // tables must be over the same range.
    void cover_opaque_of(const ClassificationTable& other);

private:
    float min_, scale_;
    std::vector<glm::vec4> entries_;
    std::vector<int> opaque_prefix_;  // count of entries with opacity > 0 up to each index
};

}  // namespace vs
