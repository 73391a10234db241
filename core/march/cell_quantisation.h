// How a compact cell's four 16-bit integers stand for a voxel's value and gradient, and the bounds of that.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/volume/volume.h"

namespace vs {

// A voxel as four signed 16-bit integers (core/README.md, Sampling): 8 bytes instead of a
// float4's 16, so a trilinear sample reads 64 bytes instead of 128.
struct CompactCell {
    std::int16_t value, gx, gy, gz;
};
static_assert(sizeof(CompactCell) == 8);

// value = s * value_scale + value_offset, gradient component = s * gradient_scale. Both maps
// are affine, so interpolating the integers and then scaling equals scaling and then
// interpolating, up to float rounding: the kernels dequantise after the trilinear blend.
struct CellQuantisation {
    static constexpr int kValueSteps = 65535;     // the sample cache's own 16-bit resolution
    static constexpr int kGradientSteps = 32767;  // per sign, for the largest component

    // Values exact when every (value - min) is an integer and the span is at most kValueSteps
    // (all 8- and 16-bit data, and any integer data of that span); otherwise kValueSteps steps
    // over the range. Gradient components in steps of max_gradient / kGradientSteps, where
    // max_gradient is the largest component magnitude in the volume.
    CellQuantisation(ValueRange range, bool integral_values, double max_gradient) {
        const double span = double(range.max) - double(range.min);
        value_exact = span == 0.0 || (integral_values && span <= kValueSteps);
        const double steps = value_exact ? span : kValueSteps;
        const double scale = value_exact ? 1.0 : span / kValueSteps;
        // Centred on zero: the integers span [-32768, 32767] at most, and small-span data
        // keeps small integers, whose float blend rounds least.
        const double half_steps = std::ceil(steps / 2.0);
        min_ = range.min;
        half_steps_ = float(half_steps);
        inv_value_scale_ = float(1.0 / scale);
        value_scale = float(scale);
        value_offset = float(double(range.min) + half_steps * scale);
        gradient_scale = float(max_gradient / kGradientSteps);
        inv_gradient_scale_ = max_gradient > 0.0 ? float(kGradientSteps / max_gradient) : 0.0f;
    }

    // In float, so the build's row loops vectorise: for exact data v - min is exact, otherwise
    // the rounding adds a few 1e-3 of a step to the half step of the bound.
    std::int16_t quantise_value(float v) const {
        const float s = std::nearbyint((v - min_) * inv_value_scale_) - half_steps_;
        return std::int16_t(std::clamp(s, -32768.0f, 32767.0f));
    }
    std::int16_t quantise_gradient(float g) const {
        const float s = std::nearbyint(g * inv_gradient_scale_);
        return std::int16_t(std::clamp(s, -float(kGradientSteps), float(kGradientSteps)));
    }

    // The largest difference between a cell's dequantised value (gradient component) and the
    // float it stands for, before float rounding; a trilinear blend of cells is a convex
    // combination, so a sample is within the same bound of the blend of the floats.
    double value_bound() const { return value_exact ? 0.0 : 0.5 * double(value_scale); }
    double gradient_bound() const { return 0.5 * double(gradient_scale); }

    float value_scale, value_offset, gradient_scale;
    bool value_exact;

private:
    float min_, half_steps_, inv_value_scale_, inv_gradient_scale_;
};

}  // namespace vs
