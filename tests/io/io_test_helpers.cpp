// Shared fixtures for the loader tests: temp folders, sample encoding, compression, assertions.
#include "io_test_helpers.h"

#include <nifti2_io.h>
#include <teem/nrrd.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
#include <fstream>
#include <random>
#include <unistd.h>

namespace vs::test {

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("vseeds-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

std::vector<double> Grid::values(double offset) const {
    std::vector<double> out;
    out.reserve(count());
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) out.push_back(value(i, j, k) + offset);
    return out;
}

void write_file(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    ASSERT_TRUE(out.good()) << "cannot write " << path;
}

void write_file(const std::string& path, const std::string& text) {
    write_file(path, std::vector<unsigned char>(text.begin(), text.end()));
}

std::vector<unsigned char> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

namespace {
template <typename T>
void append_sample(std::vector<unsigned char>& out, double value, bool big_endian) {
    const T typed = static_cast<T>(value);
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &typed, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(raw, raw + sizeof(T));
    out.insert(out.end(), raw, raw + sizeof(T));
}
}  // namespace

std::vector<unsigned char> with_random_bytes(std::vector<unsigned char> bytes, int count, std::size_t first,
                                             std::size_t last, std::mt19937& random) {
    for (int n = 0; n < count; ++n)
        bytes[std::uniform_int_distribution<std::size_t>(first, last)(random)] = (unsigned char)(random());
    return bytes;
}

std::vector<unsigned char> encode_samples(const std::vector<double>& values, ScalarType type,
                                          bool big_endian) {
    std::vector<unsigned char> out;
    for (double v : values) {
        switch (type) {
            case ScalarType::u8: append_sample<std::uint8_t>(out, v, big_endian); break;
            case ScalarType::i8: append_sample<std::int8_t>(out, v, big_endian); break;
            case ScalarType::u16: append_sample<std::uint16_t>(out, v, big_endian); break;
            case ScalarType::i16: append_sample<std::int16_t>(out, v, big_endian); break;
            case ScalarType::u32: append_sample<std::uint32_t>(out, v, big_endian); break;
            case ScalarType::i32: append_sample<std::int32_t>(out, v, big_endian); break;
            case ScalarType::f32: append_sample<float>(out, v, big_endian); break;
            case ScalarType::f64: append_sample<double>(out, v, big_endian); break;
        }
    }
    return out;
}

std::vector<unsigned char> compress(const std::vector<unsigned char>& bytes, bool gzip) {
    z_stream zs{};
    deflateInit2(&zs, Z_BEST_COMPRESSION, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY);
    std::vector<unsigned char> out(deflateBound(&zs, uLong(bytes.size())) + 64);
    zs.next_in = const_cast<unsigned char*>(bytes.data());
    zs.avail_in = uInt(bytes.size());
    zs.next_out = out.data();
    zs.avail_out = uInt(out.size());
    deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    return out;
}

void expect_grid(const Volume& volume, const Grid& grid, double offset) {
    ASSERT_EQ(volume.nx(), grid.nx);
    ASSERT_EQ(volume.ny(), grid.ny);
    ASSERT_EQ(volume.nz(), grid.nz);
    for (int k = 0; k < grid.nz; ++k)
        for (int j = 0; j < grid.ny; ++j)
            for (int i = 0; i < grid.nx; ++i)
                ASSERT_FLOAT_EQ(volume.at(i, j, k), float(grid.value(i, j, k) + offset))
                    << "voxel (" << i << "," << j << "," << k << ")";
}

const std::vector<ScalarType>& all_scalar_types() {
    static const std::vector<ScalarType> kTypes = {ScalarType::u8,  ScalarType::i8,
                                                   ScalarType::u16, ScalarType::i16,
                                                   ScalarType::u32, ScalarType::i32,
                                                   ScalarType::f32, ScalarType::f64};
    return kTypes;
}

int teem_type(ScalarType type) {
    switch (type) {
        case ScalarType::u8: return nrrdTypeUChar;
        case ScalarType::i8: return nrrdTypeChar;
        case ScalarType::u16: return nrrdTypeUShort;
        case ScalarType::i16: return nrrdTypeShort;
        case ScalarType::u32: return nrrdTypeUInt;
        case ScalarType::i32: return nrrdTypeInt;
        case ScalarType::f32: return nrrdTypeFloat;
        case ScalarType::f64: return nrrdTypeDouble;
    }
    return nrrdTypeUnknown;
}

int nifti_datatype(ScalarType type) {
    switch (type) {
        case ScalarType::u8: return DT_UINT8;
        case ScalarType::i8: return DT_INT8;
        case ScalarType::u16: return DT_UINT16;
        case ScalarType::i16: return DT_INT16;
        case ScalarType::u32: return DT_UINT32;
        case ScalarType::i32: return DT_INT32;
        case ScalarType::f32: return DT_FLOAT32;
        case ScalarType::f64: return DT_FLOAT64;
    }
    return DT_UNKNOWN;
}

void expect_load_error(const std::string& path, const std::vector<std::string>& parts,
                       const LoadOptions& options) {
    try {
        load_volume(path, options);
        ADD_FAILURE() << "loading " << path << " succeeded; expected an error mentioning "
                      << (parts.empty() ? "" : parts.front());
    } catch (const VolumeLoadError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos)
            << "error does not name the file " << path << ": " << message;
        for (const auto& part : parts)
            EXPECT_NE(message.find(part), std::string::npos)
                << "error lacks \"" << part << "\": " << message;
    }
}

}  // namespace vs::test
