// Shared reader helpers: error wording, progress/cancel, overflow-safe sizes, sample conversion.
#include "core/io/loader_support.h"

#include "core/util/memory_budget.h"
#include "core/util/path_status.h"
#include "core/volume/volume_box.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <type_traits>

namespace vs::io {

LoadContext::LoadContext(std::string path, const LoadOptions& options)
    : path_(std::move(path)), options_(options) {}

void LoadContext::fail(const std::string& problem) const {
    throw VolumeLoadError(path_ + ": " + problem);
}

void LoadContext::fail_in(const std::string& file, const std::string& problem) const {
    if (file == path_) fail(problem);
    throw VolumeLoadError(path_ + ": " + file + ": " + problem);
}

void LoadContext::throw_if_cancelled() const {
    if (options_.cancel && options_.cancel->load()) fail("loading cancelled");
}

void LoadContext::progress(double fraction) const {
    throw_if_cancelled();
    fraction = std::clamp(fraction, last_fraction_, 1.0);
    last_fraction_ = fraction;
    if (options_.progress) options_.progress(fraction);
}

std::optional<GridBox> LoadContext::read_box(glm::ivec3 dims, ScalarType source) const {
    if (!options_.box_of) return std::nullopt;
    const GridBox box = options_.box_of(dims);
    if (const auto problem = box_problem(box, dims)) fail(*problem);
    const glm::ivec3 n = box.size();
    checked_voxel_count(*this, n.x, n.y, n.z, source);
    box_ = box;
    return box;
}

namespace {

// The dimension checks of checked_voxel_count up to `limit` voxels, and the memory check when asked.
std::size_t checked_count(const LoadContext& ctx, std::int64_t nx, std::int64_t ny, std::int64_t nz,
                          ScalarType source, std::int64_t limit, bool check_memory) {
    std::ostringstream dims;
    dims << nx << "x" << ny << "x" << nz;
    if (nx <= 0 || ny <= 0 || nz <= 0)
        ctx.fail("dimensions " + dims.str() + " must all be positive");
    // Each axis is a Volume's int, so nx * ny cannot overflow; the third factor is compared by
    // division, so no product is formed beyond the limit.
    constexpr std::int64_t kMaxAxis = std::numeric_limits<int>::max();
    if (nx > kMaxAxis || ny > kMaxAxis || nz > kMaxAxis) {
        std::ostringstream m;
        m << "dimensions " << dims.str() << " exceed the limit of " << kMaxAxis << " voxels along an axis";
        ctx.fail(m.str());
    }
    if (nx * ny > limit || nz > limit / (nx * ny)) {
        std::ostringstream m;
        m << "dimensions " << dims.str() << " exceed the limit of " << limit << " voxels";
        ctx.fail(m.str());
    }
    if (check_memory)
        if (auto shortfall = volume_memory_shortfall(nx, ny, nz, source)) ctx.fail(*shortfall);
    return std::size_t(nx * ny * nz);
}

}  // namespace

std::size_t checked_voxel_count(const LoadContext& ctx, std::int64_t nx, std::int64_t ny,
                                std::int64_t nz, ScalarType source) {
    return checked_count(ctx, nx, ny, nz, source, Volume::kMaxVoxels, true);
}

std::size_t checked_grid_count(const LoadContext& ctx, std::int64_t nx, std::int64_t ny, std::int64_t nz,
                               ScalarType source) {
    if (!ctx.options().box_of) return checked_voxel_count(ctx, nx, ny, nz, source);
    return checked_count(ctx, nx, ny, nz, source, kMaxBoxedGridVoxels, false);
}

std::uint64_t resident_bytes_per_voxel(StorageType storage, std::uint64_t voxels,
                                       std::optional<std::uint64_t> available) {
    return storage_type_size(storage) + (gradient_cells_fit(voxels, available) ? kCellBytesPerVoxel : 0);
}

std::optional<std::string> volume_memory_shortfall(std::int64_t nx, std::int64_t ny, std::int64_t nz,
                                                   ScalarType source) {
    const auto available = available_memory_bytes();
    if (!available) return std::nullopt;
    const std::uint64_t voxels = std::uint64_t(nx) * std::uint64_t(ny) * std::uint64_t(nz);
    const std::uint64_t per_voxel = resident_bytes_per_voxel(storage_type_for(source), voxels, available);
    std::ostringstream what;
    what << "a " << nx << "x" << ny << "x" << nz << " " << scalar_type_name(source) << " volume (" << per_voxel
         << " bytes per voxel to load and render)";
    return memory_shortfall(voxels * per_voxel, *available, what.str());
}

void check_frame(const LoadContext& ctx, std::int64_t frames, const std::string& what) {
    ctx.set_frames(int(std::min<std::int64_t>(frames, std::numeric_limits<int>::max())));
    if (ctx.frame() < 0 || ctx.frame() >= frames) {
        std::ostringstream m;
        m << "volume.frame " << ctx.frame() << " is out of range: the file holds " << frames << " "
          << (frames == 1 ? "volume" : what) << " (frames 0.." << frames - 1 << ")";
        ctx.fail(m.str());
    }
    if (frames > 1) {
        std::ostringstream m;
        m << "the file holds " << frames << " " << what << "; frame " << ctx.frame()
          << " was read (scene key volume.frame picks another)";
        ctx.note(m.str());
    }
}

std::size_t byte_count(std::size_t voxels, ScalarType type) {
    return voxels * scalar_type_size(type);
}

bool scalar_type_from_name(std::string_view name, ScalarType& type) {
    static constexpr struct {
        std::string_view name;
        ScalarType type;
    } kNames[] = {{"uint8", ScalarType::u8},    {"int8", ScalarType::i8},
                  {"uint16", ScalarType::u16},  {"int16", ScalarType::i16},
                  {"uint32", ScalarType::u32},  {"int32", ScalarType::i32},
                  {"float32", ScalarType::f32}, {"float64", ScalarType::f64}};
    for (const auto& entry : kNames) {
        if (entry.name == name) {
            type = entry.type;
            return true;
        }
    }
    return false;
}

namespace {

// Converts From samples (swapped when asked) to To; counts the integers float cannot hold
// exactly (beyond 2^24) in `inexact`.
template <typename From, typename To>
void convert_typed(const LoadContext& ctx, const unsigned char* bytes, std::size_t count,
                   bool swap_bytes, To* out, double from, double to, std::size_t& inexact) {
    constexpr double kExactInFloat = double(1 << 24);
    // Chunks keep progress smooth and cancellation prompt without a check per voxel.
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    for (std::size_t begin = 0; begin < count; begin += kChunk) {
        const std::size_t end = std::min(count, begin + kChunk);
        for (std::size_t n = begin; n < end; ++n) {
            unsigned char raw[sizeof(From)];
            std::memcpy(raw, bytes + n * sizeof(From), sizeof(From));
            if (swap_bytes) std::reverse(raw, raw + sizeof(From));
            From value;
            std::memcpy(&value, raw, sizeof(From));
            if constexpr (std::is_same_v<From, double>) {
                // A finite double beyond float's range would become Inf and then pass for a
                // NaN/Inf voxel; say what it really is.
                if (std::isfinite(value) && std::fabs(value) > double(std::numeric_limits<float>::max())) {
                    std::ostringstream m;
                    m << "voxel " << n << " holds " << value << ", beyond the float range (+-"
                      << std::numeric_limits<float>::max() << ") the renderer works in; rescale the data";
                    ctx.fail(m.str());
                }
            }
            if constexpr (std::is_integral_v<From> && sizeof(From) == 4)
                if (std::fabs(double(value)) > kExactInFloat) ++inexact;
            out[n] = static_cast<To>(value);
        }
        ctx.progress(from + (to - from) * double(end) / double(count));
    }
}

// Calls f(From{}) with From the C++ type of `type`.
template <typename F>
decltype(auto) with_scalar_type(ScalarType type, F&& f) {
    switch (type) {
        case ScalarType::u8: return f(std::uint8_t{});
        case ScalarType::i8: return f(std::int8_t{});
        case ScalarType::u16: return f(std::uint16_t{});
        case ScalarType::i16: return f(std::int16_t{});
        case ScalarType::u32: return f(std::uint32_t{});
        case ScalarType::i32: return f(std::int32_t{});
        case ScalarType::f32: return f(float{});
        case ScalarType::f64: break;
    }
    return f(double{});
}

}  // namespace

void note_float32_storage(const LoadContext& ctx, ScalarType type, std::size_t inexact) {
    std::ostringstream m;
    m << scalar_type_name(type) << " voxels are held as float32, the widest type the renderer stores";
    if (type == ScalarType::f64)
        m << ": digits beyond float's 7 significant ones are lost";
    else if (inexact > 0)
        m << ": " << inexact << " voxels lie beyond +-2^24 (16777216) and were rounded to the nearest float";
    else
        m << " (every value is below 2^24, so none changed)";
    ctx.note(m.str());
}

void convert_samples(const LoadContext& ctx, const void* bytes, std::size_t count,
                     ScalarType type, bool swap_bytes, std::vector<float>& out, double from,
                     double to) {
    out.resize(count);
    std::size_t inexact = 0;
    const auto* in = static_cast<const unsigned char*>(bytes);
    with_scalar_type(type, [&](auto sample) {
        using From = decltype(sample);
        convert_typed<From, float>(ctx, in, count, swap_bytes && sizeof(From) > 1, out.data(), from, to, inexact);
    });
}

void convert_in_place(const LoadContext& ctx, VoxelStorage& storage, ScalarType type, bool swap_bytes, double from,
                      double to) {
    if (type == ScalarType::f64 || storage.type() != storage_type_for(type))
        throw std::logic_error("convert_in_place: the storage cannot hold this type in place");
    std::size_t inexact = 0;
    auto* data = static_cast<unsigned char*>(storage.mutable_data());
    const std::size_t count = storage.count();
    // Each element is read whole before its slot is written, and both have the same size.
    with_scalar_type(type, [&](auto sample) {
        using From = decltype(sample);
        if constexpr (std::is_same_v<From, std::uint32_t> || std::is_same_v<From, std::int32_t>) {
            convert_typed<From, float>(ctx, data, count, swap_bytes, reinterpret_cast<float*>(data), from, to, inexact);
        } else if constexpr (!std::is_same_v<From, double> && sizeof(From) > 1) {
            if (swap_bytes)
                convert_typed<From, From>(ctx, data, count, true, reinterpret_cast<From*>(data), from, to, inexact);
        }
    });
    ctx.progress(to);
    if (type == ScalarType::u32 || type == ScalarType::i32) note_float32_storage(ctx, type, inexact);
}

VoxelStorage owned_voxels(const LoadContext& ctx, const void* bytes, std::size_t count, ScalarType type,
                          bool swap_bytes, double from, double to) {
    VoxelStorage storage = VoxelStorage::allocate(storage_type_for(type), count);
    const auto* in = static_cast<const unsigned char*>(bytes);
    if (type == ScalarType::f64) {
        std::size_t inexact = 0;
        convert_typed<double, float>(ctx, in, count, swap_bytes, static_cast<float*>(storage.mutable_data()), from, to,
                                     inexact);
        note_float32_storage(ctx, type, inexact);
        return storage;
    }
    // Copied as they are (in chunks, for progress and cancellation), then swapped or converted.
    constexpr std::size_t kChunk = std::size_t(1) << 24;
    auto* out = static_cast<unsigned char*>(storage.mutable_data());
    const std::size_t total = byte_count(count, type);
    const double middle = from + (to - from) * 0.5;
    for (std::size_t begin = 0; begin < total; begin += kChunk) {
        const std::size_t n = std::min(kChunk, total - begin);
        std::memcpy(out + begin, in + begin, n);
        ctx.progress(from + (middle - from) * double(begin + n) / double(total));
    }
    convert_in_place(ctx, storage, type, swap_bytes, middle, to);
    return storage;
}

std::string display_name(const std::string& path) {
    std::filesystem::path p(path);
    if (!p.has_filename()) p = p.parent_path();  // "folder/" names the folder
    return p.filename().string();
}

void rescale_values(const LoadContext& ctx, const std::string& file, std::vector<float>& values, double slope,
                    double intercept, const char* slope_key, const char* intercept_key) {
    for (float& v : values) {
        const double result = slope * double(v) + intercept;
        if (std::isfinite(v) && !(std::fabs(result) <= double(std::numeric_limits<float>::max()))) {
            std::ostringstream m;
            m << slope_key << " " << slope << " and " << intercept_key << " " << intercept << " scale the value " << v
              << " to " << result << ", beyond the float range the renderer works in";
            ctx.fail_in(file, m.str());
        }
        v = float(result);
    }
}

std::uintmax_t regular_file_size(const LoadContext& ctx, const std::string& file) {
    if (const auto reason = unreachable_reason(file)) ctx.fail_in(file, "file " + *reason);
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (!std::filesystem::is_regular_file(status)) ctx.fail_in(file, "not a regular file");
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) ctx.fail_in(file, "cannot read its size (" + ec.message() + ")");
    return size;
}

}  // namespace vs::io
