// The paper's sample cache: per ray its geometry, per sample the quantised value and shade.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/ray_march.h"

namespace vs {

// A fixed-size array left uninitialised: the cache's sample arrays are hundreds of megabytes
// and every element is written by the fill, so zeroing them first would only cost time.
template <class T>
class UninitialisedArray {
public:
    // Keeps the old block when it is big enough and not wastefully so: a re-fill after a camera
    // move then writes into pages already mapped instead of faulting in hundreds of MB again.
    void reset(std::size_t n) {
        if (n > capacity_ || n < capacity_ / 2) {
            data_.reset(n ? new T[n] : nullptr);
            capacity_ = n;
        }
        size_ = n;
    }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    const T* data() const { return data_.get(); }
    std::size_t size() const { return size_; }

private:
    std::unique_ptr<T[]> data_;
    std::size_t size_ = 0, capacity_ = 0;
};

// One cached sample: quantised value and unorm16 shade side by side, so a chunk of 16 is one
// 64-byte line (16-bit values) or 48 bytes (8-bit): one memory access where the re-composite
// jumps into a ray.
struct CachedSample16 {
    std::uint16_t value;
    std::uint16_t shade;
};
#pragma pack(push, 1)
struct CachedSample8 {
    std::uint8_t value;
    std::uint16_t shade;
};
#pragma pack(pop)
static_assert(sizeof(CachedSample8) == 3, "8-bit samples take three bytes");

class SampleCache {
public:
    // What the cache was built for; any difference means it cannot be reused (see cache_key).
    std::string key;
    int width = 0, height = 0;
    int value_bits = 16;
    int stride = 1;           // 1: every pixel cached; 4: only the progressive base level
    bool complete = false;    // false while filling or after a cancelled fill

    // Sizes the cache for the given ray geometries (only pixels on the `stride` grid) and
    // returns its byte size; nothing is allocated.
    static std::size_t bytes_needed(const std::vector<RayGeometry>& rays, int width, int stride,
                                    int value_bits);
    void allocate(const std::vector<RayGeometry>& rays, int width, int height, int stride,
                  int value_bits, ValueRange range, double max_shade);

    bool has_pixel(int x, int y) const { return x % stride == 0 && y % stride == 0; }
    const RayGeometry& geometry(int x, int y) const { return rays_[pixel(x, y)]; }
    std::uint64_t offset(int x, int y) const { return offsets_[pixel(x, y)]; }

    // Ray offsets are multiples of kChunk, so every chunk belongs to one ray and the thread
    // filling that ray owns its min/max: no locking.
    static constexpr std::uint64_t kChunk = 16;

    void store(std::uint64_t at, float value, float shade) {
        const double qd = std::clamp((double(value) - value_min_) * value_to_q_, 0.0, q_max_);
        const std::uint16_t q = std::uint16_t(qd + 0.5);
        const auto s = std::uint16_t(std::clamp(double(shade) * shade_to_q_, 0.0, 65535.0) + 0.5);
        if (value_bits == 8)
            samples8_[at] = {std::uint8_t(q), s};
        else
            samples16_[at] = {q, s};
        const std::uint64_t c = at / kChunk;
        chunk_min_[c] = std::min(chunk_min_[c], q);
        chunk_max_[c] = std::max(chunk_max_[c], q);
    }
    // The quantised value range of the samples in chunk `at / kChunk`.
    std::uint16_t chunk_min(std::uint64_t at) const { return chunk_min_[at / kChunk]; }
    std::uint16_t chunk_max(std::uint64_t at) const { return chunk_max_[at / kChunk]; }
    const CachedSample8* samples8() const { return samples8_.data(); }
    const CachedSample16* samples16() const { return samples16_.data(); }
    float shade_scale() const { return float(q_to_shade_); }
    float decode(std::uint16_t q) const { return float(value_min_ + double(q) * q_to_value_); }

    std::size_t bytes() const;
    std::uint64_t sample_count() const { return samples_; }

private:
    std::size_t pixel(int x, int y) const {
        return std::size_t(y / stride) * std::size_t((width + stride - 1) / stride) + x / stride;
    }
    std::vector<RayGeometry> rays_;
    std::vector<std::uint64_t> offsets_;
    // Shades are unorm16 of S / max S: uniform precision over the whole range of S.
    UninitialisedArray<CachedSample8> samples8_;
    UninitialisedArray<CachedSample16> samples16_;
    std::vector<std::uint16_t> chunk_min_, chunk_max_;  // quantised, per kChunk samples
    std::uint64_t samples_ = 0;
    double value_min_ = 0, value_to_q_ = 0, q_to_value_ = 0, q_max_ = 0;
    double shade_to_q_ = 0, q_to_shade_ = 0;
};

}  // namespace vs
