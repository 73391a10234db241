// Shared reader helpers: error wording, progress/cancel, overflow-safe sizes, sample conversion.
#include "core/io/loader_support.h"

#include "core/util/memory_budget.h"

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

std::size_t checked_voxel_count(const LoadContext& ctx, std::int64_t nx, std::int64_t ny,
                                std::int64_t nz) {
    std::ostringstream dims;
    dims << nx << "x" << ny << "x" << nz;
    if (nx <= 0 || ny <= 0 || nz <= 0)
        ctx.fail("dimensions " + dims.str() + " must all be positive");
    // Each factor is checked against the limit before multiplying, so no product can overflow.
    const std::int64_t limit = Volume::kMaxVoxels;
    if (nx > limit || ny > limit || nz > limit || nx * ny > limit || nx * ny * nz > limit) {
        std::ostringstream m;
        m << "dimensions " << dims.str() << " exceed the limit of " << limit << " voxels";
        ctx.fail(m.str());
    }
    if (auto shortfall = volume_memory_shortfall(nx, ny, nz)) ctx.fail(*shortfall);
    return std::size_t(nx * ny * nz);
}

std::optional<std::string> volume_memory_shortfall(std::int64_t nx, std::int64_t ny, std::int64_t nz) {
    const std::uint64_t needed = std::uint64_t(nx) * std::uint64_t(ny) * std::uint64_t(nz) * kRenderBytesPerVoxel;
    std::ostringstream what;
    what << "a " << nx << "x" << ny << "x" << nz << " volume (" << kRenderBytesPerVoxel
         << " bytes per voxel to load and render)";
    return memory_shortfall(needed, what.str());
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

template <typename T>
void convert_typed(const LoadContext& ctx, const unsigned char* bytes, std::size_t count,
                   bool swap_bytes, float* out, double from, double to) {
    // Chunks keep progress smooth and cancellation prompt without a check per voxel.
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    for (std::size_t begin = 0; begin < count; begin += kChunk) {
        const std::size_t end = std::min(count, begin + kChunk);
        for (std::size_t n = begin; n < end; ++n) {
            unsigned char raw[sizeof(T)];
            std::memcpy(raw, bytes + n * sizeof(T), sizeof(T));
            if (swap_bytes) std::reverse(raw, raw + sizeof(T));
            T value;
            std::memcpy(&value, raw, sizeof(T));
            if constexpr (std::is_same_v<T, double>) {
                // A finite double beyond float's range would become Inf and then pass for a
                // NaN/Inf voxel; say what it really is.
                if (std::isfinite(value) && std::fabs(value) > double(std::numeric_limits<float>::max())) {
                    std::ostringstream m;
                    m << "voxel " << n << " holds " << value << ", beyond the float range (+-"
                      << std::numeric_limits<float>::max() << ") the renderer works in; rescale the data";
                    ctx.fail(m.str());
                }
            }
            out[n] = static_cast<float>(value);
        }
        ctx.progress(from + (to - from) * double(end) / double(count));
    }
}

}  // namespace

void convert_samples(const LoadContext& ctx, const void* bytes, std::size_t count,
                     ScalarType type, bool swap_bytes, std::vector<float>& out, double from,
                     double to) {
    out.resize(count);
    const auto* in = static_cast<const unsigned char*>(bytes);
    switch (type) {
        case ScalarType::u8: return convert_typed<std::uint8_t>(ctx, in, count, false, out.data(), from, to);
        case ScalarType::i8: return convert_typed<std::int8_t>(ctx, in, count, false, out.data(), from, to);
        case ScalarType::u16: return convert_typed<std::uint16_t>(ctx, in, count, swap_bytes, out.data(), from, to);
        case ScalarType::i16: return convert_typed<std::int16_t>(ctx, in, count, swap_bytes, out.data(), from, to);
        case ScalarType::u32: return convert_typed<std::uint32_t>(ctx, in, count, swap_bytes, out.data(), from, to);
        case ScalarType::i32: return convert_typed<std::int32_t>(ctx, in, count, swap_bytes, out.data(), from, to);
        case ScalarType::f32: return convert_typed<float>(ctx, in, count, swap_bytes, out.data(), from, to);
        case ScalarType::f64: return convert_typed<double>(ctx, in, count, swap_bytes, out.data(), from, to);
    }
}

std::string display_name(const std::string& path) {
    std::filesystem::path p(path);
    if (!p.has_filename()) p = p.parent_path();  // "folder/" names the folder
    return p.filename().string();
}

std::uintmax_t regular_file_size(const LoadContext& ctx, const std::string& file) {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status)) ctx.fail_in(file, "file does not exist");
    if (!std::filesystem::is_regular_file(status)) ctx.fail_in(file, "not a regular file");
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) ctx.fail_in(file, "cannot read its size (" + ec.message() + ")");
    return size;
}

}  // namespace vs::io
