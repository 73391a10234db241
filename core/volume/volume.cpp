// Volume construction checks, value range, NaN/Inf handling and the cached histogram.
#include "volume.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/volume/box_values.h"

namespace vs {
namespace {

// Spacings a renderer in float can use: positions, distances and their squares stay finite and
// keep precision, and a ray crosses the long axis in a bounded number of samples.
constexpr double kMinSpacing = 1e-6, kMaxSpacing = 1e6, kMaxAnisotropy = 1e4;
// Differences of values over a voxel step (gradients), and their squares in the shading, must
// stay finite in float: FLT_MAX is 3.4e38, so |gradient| is kept below 1e18.
constexpr double kMaxValueSlope = 1e18;

void check_spacing(glm::dvec3 sp) {
    std::ostringstream m;
    m << "voxel spacing (" << sp.x << ", " << sp.y << ", " << sp.z << ") ";
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(sp[a]) || sp[a] <= 0.0)
            throw std::invalid_argument(m.str() + "must be finite and positive");
    const double lo = std::min({sp.x, sp.y, sp.z}), hi = std::max({sp.x, sp.y, sp.z});
    if (lo < kMinSpacing || hi > kMaxSpacing) {
        m << "is out of range: each must be between " << kMinSpacing << " and " << kMaxSpacing;
        throw std::invalid_argument(m.str());
    }
    if (hi / lo > kMaxAnisotropy) {
        m << "is too anisotropic: the largest may be at most " << kMaxAnisotropy << " times the smallest";
        throw std::invalid_argument(m.str());
    }
}

void check_value_range(ValueRange r, double voxel_step) {
    const double span = double(r.max) - double(r.min);
    if (span / voxel_step > kMaxValueSlope || span > double(std::numeric_limits<float>::max())) {
        std::ostringstream m;
        m << "value range " << r.min << " .. " << r.max << " is too wide to render in float "
          << "(max - min over the voxel step must stay below " << kMaxValueSlope << "); rescale the data";
        throw std::invalid_argument(m.str());
    }
}

}  // namespace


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

// Every bin count asked for so far (the panes ask for 256 and the statistics for 4096; a scan of
// a big volume takes a second, so neither may push the other out).
struct Volume::HistogramCache {
    std::mutex mutex;
    std::map<int, std::vector<std::uint64_t>> counts;
};

namespace {
std::uint64_t next_volume_id() {
    static std::atomic<std::uint64_t> counter{1};
    return counter++;
}

// The finite range of the voxels and how many are not finite (only float data can have any).
template <class T>
ValueRange finite_range(const T* p, std::size_t n, std::size_t& non_finite) {
    if constexpr (std::is_floating_point_v<T>) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (std::size_t i = 0; i < n; ++i) {
            if (std::isfinite(p[i])) {
                lo = std::min(lo, p[i]);
                hi = std::max(hi, p[i]);
            } else {
                ++non_finite;
            }
        }
        if (non_finite == n) lo = hi = 0.0f;
        return {lo, hi};
    } else {
        T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
        for (std::size_t i = 0; i < n; ++i) {  // vectorises: no branch
            lo = std::min(lo, p[i]);
            hi = std::max(hi, p[i]);
        }
        return {float(lo), float(hi)};
    }
}

}  // namespace

Volume::Volume(int nx, int ny, int nz, glm::dvec3 spacing, std::vector<float> values,
               ScalarType source_type, std::string name)
    : Volume(nx, ny, nz, spacing, VoxelStorage::from_floats(std::move(values)), source_type, std::move(name)) {}

Volume::Volume(int nx, int ny, int nz, glm::dvec3 spacing, VoxelStorage voxels, ScalarType source_type,
               std::string name)
    : dims_{nx, ny, nz},
      spacing_(spacing),
      voxels_(std::move(voxels)),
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
    if (std::size_t(count) != voxels_.count()) {
        std::ostringstream m;
        m << "volume of " << nx << "x" << ny << "x" << nz << " needs " << count
          << " values, got " << voxels_.count();
        throw std::invalid_argument(m.str());
    }
    check_spacing(spacing_);
    range_ = voxels_.visit([&](const auto* p) { return finite_range(p, voxels_.count(), non_finite_); });
    // NaN/Inf voxels are set to the range minimum, and whoever loads the volume reports the
    // count once. Mapped memory cannot be written, so the loader copies such data first.
    if (non_finite_ > 0) {
        if (voxels_.is_borrowed())
            throw std::invalid_argument("mapped float voxels include " + std::to_string(non_finite_) +
                                        " NaN or infinite values, which cannot be replaced in the map");
        float* v = voxels_.mutable_as<float>();
        for (std::size_t i = 0; i < voxels_.count(); ++i)
            if (!std::isfinite(v[i])) v[i] = range_.min;
    }
    check_value_range(range_, voxel_step());
}

Volume::Volume(Described, glm::ivec3 dims, glm::dvec3 spacing, ScalarType source_type, std::string name)
    : dims_{dims.x, dims.y, dims.z},
      spacing_(spacing),
      source_type_(source_type),
      name_(std::move(name)),
      id_(next_volume_id()),
      holds_voxels_(false),
      histogram_cache_(std::make_shared<HistogramCache>()) {
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0 || std::int64_t(dims.x) * dims.y * dims.z > kMaxVoxels)
        throw std::invalid_argument("a described volume's dimensions must be positive and within the voxel limit");
    check_spacing(spacing_);
}

std::shared_ptr<Volume> Volume::described(glm::ivec3 dims, glm::dvec3 spacing, ScalarType source_type, std::string name,
                                          ValueRange range, std::map<int, std::vector<std::uint64_t>> histograms) {
    auto v = std::shared_ptr<Volume>(new Volume(Described{}, dims, spacing, source_type, std::move(name)));
    if (!std::isfinite(range.min) || !std::isfinite(range.max) || range.min > range.max)
        throw std::invalid_argument("a described volume's range must be finite, min <= max");
    v->range_ = range;
    check_value_range(v->range_, v->voxel_step());
    for (auto& [bins, counts] : histograms)
        if (int(counts.size()) != bins || bins < 1)
            throw std::invalid_argument("a described volume's histogram of " + std::to_string(bins) + " bins has " +
                                        std::to_string(counts.size()) + " counts");
    v->histogram_cache_->counts = std::move(histograms);
    return v;
}

void Volume::require_voxels(const char* what) const {
    if (!holds_voxels_)
        throw std::invalid_argument(std::string(what) + ": the voxels of \"" + name_ +
                                    "\" are held by another process (a render server), not this one");
}

double Volume::voxel_step() const { return std::min({spacing_.x, spacing_.y, spacing_.z}); }

void Volume::set_physical_space(const PhysicalSpace& space) {
    if (const char* problem = space.problem())
        throw std::invalid_argument(std::string("volume orientation: ") + problem);
    physical_ = space;
}

void Volume::set_part(const VolumePart& part) {
    auto fail = [](const std::string& what) { throw std::invalid_argument("volume part: " + what); };
    auto text = [](glm::ivec3 v) {
        return std::to_string(v.x) + "x" + std::to_string(v.y) + "x" + std::to_string(v.z);
    };
    const glm::ivec3 n = part.whole_dims;
    if (part.held.size() != dims()) fail("holds " + text(part.held.size()) + " voxels but the volume has " + text(dims()));
    for (int a = 0; a < 3; ++a) {
        if (part.held.lo[a] < 0 || part.held.hi[a] > n[a])
            fail("held box reaches outside the whole grid of " + text(n) + " voxels");
        if (part.owned.lo[a] >= part.owned.hi[a] && n[a] > 1) fail("owned box is empty");
        if (part.owned.lo[a] < part.held.lo[a] || part.owned.hi[a] > part.held.hi[a])
            fail("owned box reaches outside the held one");
    }
    if (!(double(part.whole_min) <= double(range_.min) && double(range_.max) <= double(part.whole_max)))
        fail("whole range [" + std::to_string(part.whole_min) + ", " + std::to_string(part.whole_max) +
             "] does not contain this part's values [" + std::to_string(range_.min) + ", " +
             std::to_string(range_.max) + "]");
    if (const char* problem = part.whole_space.problem()) fail(std::string("whole grid orientation: ") + problem);
    part_ = part;
    range_ = ValueRange{part.whole_min, part.whole_max};
    check_value_range(range_, voxel_step());
}

glm::dvec3 Volume::world_extent() const {
    return glm::dvec3(nx() - 1, ny() - 1, nz() - 1) * spacing_;
}

std::vector<std::uint64_t> Volume::histogram(int bins) const {
    bins = std::clamp(bins, 1, 1 << 16);
    std::lock_guard<std::mutex> lock(histogram_cache_->mutex);
    if (!holds_voxels_ && !histogram_cache_->counts.count(bins))
        throw std::invalid_argument("the histogram of " + std::to_string(bins) + " bins of \"" + name_ +
                                    "\" is not known here: its voxels are held by another process");
    auto& cached = histogram_cache_->counts[bins];
    if (cached.empty()) cached = box_histogram(*this, GridBox{{0, 0, 0}, dims()}, range_, bins);
    return cached;
}

}  // namespace vs
