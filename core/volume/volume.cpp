// Volume construction checks, value range, NaN/Inf handling and the cached histogram.
#include "volume.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace vs {

const char* scalar_type_name(ScalarType t) {
    switch (t) {
        case ScalarType::u8: return "uint8";
        case ScalarType::i8: return "int8";
        case ScalarType::u16: return "uint16";
        case ScalarType::i16: return "int16";
        case ScalarType::u32: return "uint32";
        case ScalarType::i32: return "int32";
        case ScalarType::f32: return "float32";
        case ScalarType::f64: return "float64";
    }
    return "unknown";
}

std::size_t scalar_type_size(ScalarType t) {
    switch (t) {
        case ScalarType::u8: case ScalarType::i8: return 1;
        case ScalarType::u16: case ScalarType::i16: return 2;
        case ScalarType::u32: case ScalarType::i32: case ScalarType::f32: return 4;
        case ScalarType::f64: return 8;
    }
    return 0;
}

struct Volume::HistogramCache {
    std::mutex mutex;
    int bins = 0;
    std::vector<std::uint64_t> counts;
};

namespace {
std::uint64_t next_volume_id() {
    static std::atomic<std::uint64_t> counter{1};
    return counter++;
}
}  // namespace

Volume::Volume(int nx, int ny, int nz, glm::dvec3 spacing, std::vector<float> values,
               ScalarType source_type, std::string name)
    : dims_{nx, ny, nz},
      spacing_(spacing),
      values_(std::move(values)),
      source_type_(source_type),
      name_(std::move(name)),
      id_(next_volume_id()),
      histogram_cache_(std::make_shared<HistogramCache>()) {
    if (nx <= 0 || ny <= 0 || nz <= 0) {
        std::ostringstream m;
        m << "volume dimensions must be positive, got " << nx << "x" << ny << "x" << nz;
        throw std::invalid_argument(m.str());
    }
    const std::int64_t count = std::int64_t(nx) * ny * nz;
    if (std::int64_t(nx) > kMaxVoxels || std::int64_t(ny) > kMaxVoxels ||
        std::int64_t(nz) > kMaxVoxels || count > kMaxVoxels) {
        std::ostringstream m;
        m << "volume of " << nx << "x" << ny << "x" << nz << " voxels exceeds the limit of "
          << kMaxVoxels << " voxels";
        throw std::invalid_argument(m.str());
    }
    if (std::size_t(count) != values_.size()) {
        std::ostringstream m;
        m << "volume of " << nx << "x" << ny << "x" << nz << " needs " << count
          << " values, got " << values_.size();
        throw std::invalid_argument(m.str());
    }
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(spacing_[a]) || spacing_[a] <= 0.0) {
            std::ostringstream m;
            m << "voxel spacing must be finite and positive, got (" << spacing_.x << ", "
              << spacing_.y << ", " << spacing_.z << ")";
            throw std::invalid_argument(m.str());
        }
    }
    float lo = std::numeric_limits<float>::infinity();
    float hi = -lo;
    for (float v : values_) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        } else {
            ++non_finite_;
        }
    }
    if (non_finite_ == values_.size()) lo = hi = 0.0f;
    // NaN/Inf voxels are zeroed to the range minimum, and the count is reported once
    // by whoever loads the volume.
    if (non_finite_ > 0)
        for (float& v : values_)
            if (!std::isfinite(v)) v = lo;
    range_ = {lo, hi};
}

double Volume::voxel_step() const { return std::min({spacing_.x, spacing_.y, spacing_.z}); }

glm::dvec3 Volume::world_extent() const {
    return glm::dvec3(nx() - 1, ny() - 1, nz() - 1) * spacing_;
}

std::vector<std::uint64_t> Volume::histogram(int bins) const {
    bins = std::clamp(bins, 1, 1 << 16);
    std::lock_guard<std::mutex> lock(histogram_cache_->mutex);
    if (histogram_cache_->bins != bins) {
        std::vector<std::uint64_t> counts(std::size_t(bins), 0);
        const double span = range_.span();
        for (float v : values_) {
            int b = span > 0 ? int((double(v) - range_.min) / span * bins) : 0;
            counts[std::size_t(std::clamp(b, 0, bins - 1))]++;
        }
        histogram_cache_->counts = std::move(counts);
        histogram_cache_->bins = bins;
    }
    return histogram_cache_->counts;
}

}  // namespace vs
