// Phantoms streamed to raw files in slabs of slices filled in parallel.
#include "core/io/phantom_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/util/parallel_for.h"

namespace vs::io {
namespace {

template <class T>
T to_sample(float v) {
    if constexpr (std::is_floating_point_v<T>) {
        return v;
    } else {
        const float lo = float(std::numeric_limits<T>::lowest()), hi = float(std::numeric_limits<T>::max());
        return T(std::clamp(std::nearbyint(v), lo, hi));
    }
}

template <class T>
void write_slabs(const PhantomField& field, glm::ivec3 n, std::ofstream& out, const std::string& path,
                 const std::function<void(double)>& progress) {
    // Slabs of about 16 MB: big enough for the parallel fill and the disk, small beside any volume.
    const std::size_t slice = std::size_t(n.x) * std::size_t(n.y);
    const int slab = int(std::clamp<std::size_t>((std::size_t(16) << 20) / (slice * sizeof(T) + 1), 1, 256));
    std::vector<T> buffer(slice * std::size_t(slab));
    for (int k0 = 0; k0 < n.z; k0 += slab) {
        const int k1 = std::min(n.z, k0 + slab);
        parallel_for(k0, k1, [&](int k) {
            T* s = buffer.data() + std::size_t(k - k0) * slice;
            for (int j = 0; j < n.y; ++j)
                for (int i = 0; i < n.x; ++i) s[std::size_t(j) * std::size_t(n.x) + std::size_t(i)] = to_sample<T>(field.value(i, j, k));
        });
        out.write(reinterpret_cast<const char*>(buffer.data()), std::streamsize(std::size_t(k1 - k0) * slice * sizeof(T)));
        if (!out) throw std::runtime_error(path + ": cannot be written: " + std::strerror(errno));
        if (progress) progress(double(k1) / double(n.z));
    }
}

}  // namespace

std::string phantom_raw_name(const std::string& phantom, glm::ivec3 size, ScalarType type) {
    return phantom + "_" + std::to_string(size.x) + "x" + std::to_string(size.y) + "x" + std::to_string(size.z) + "_" +
           scalar_type_name(type) + ".raw";
}

void write_phantom_raw(const PhantomField& field, glm::ivec3 size, ScalarType type, const std::string& path,
                       const std::function<void(double)>& progress) {
    if (size.x <= 0 || size.y <= 0 || size.z <= 0) throw std::invalid_argument("phantom size must be positive");
    static_assert(std::numeric_limits<float>::is_iec559, "raw float samples are IEEE 754");
    static_assert(std::endian::native == std::endian::little, "raw samples are written little-endian as they lie");
    const std::string partial = path + ".partial";
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(partial + ": cannot be created: " + std::strerror(errno));
        try {
            switch (type) {
                case ScalarType::u8: write_slabs<std::uint8_t>(field, size, out, partial, progress); break;
                case ScalarType::i8: write_slabs<std::int8_t>(field, size, out, partial, progress); break;
                case ScalarType::u16: write_slabs<std::uint16_t>(field, size, out, partial, progress); break;
                case ScalarType::i16: write_slabs<std::int16_t>(field, size, out, partial, progress); break;
                case ScalarType::f32: write_slabs<float>(field, size, out, partial, progress); break;
                default:
                    throw std::invalid_argument(std::string("phantoms are written as uint8, int8, uint16, int16 or float32, not ") +
                                                scalar_type_name(type));
            }
            out.close();
            if (!out) throw std::runtime_error(partial + ": cannot be written: " + std::strerror(errno));
        } catch (...) {
            out.close();
            std::filesystem::remove(partial);
            throw;
        }
    }
    std::error_code ec;
    std::filesystem::rename(partial, path, ec);
    if (ec) {
        std::filesystem::remove(partial);
        throw std::runtime_error(path + ": cannot be written: " + ec.message());
    }
}

}  // namespace vs::io
