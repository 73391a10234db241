// Shared fixtures for the loader tests: temp folders, synthetic volumes, error assertions.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/io/load_volume.h"

namespace vs::test {

// A fresh folder under the system temp dir, removed when the test ends.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// A small volume with distinct values per voxel that fit every type: value(i,j,k) in [0,120].
struct Grid {
    int nx = 5, ny = 4, nz = 3;
    double value(int i, int j, int k) const { return double((i * 7 + j * 13 + k * 29) % 121); }
    std::size_t count() const { return std::size_t(nx) * ny * nz; }
    // Values in x-fastest order, shifted by `offset` (to exercise signed types).
    std::vector<double> values(double offset = 0.0) const;
};

// Writes `bytes` to `path` (creating or replacing the file).
void write_file(const std::string& path, const std::vector<unsigned char>& bytes);
void write_file(const std::string& path, const std::string& text);
std::vector<unsigned char> read_file(const std::string& path);

// `bytes` with `count` bytes at random places in [first, last] set to random values: the damage
// the seeded mutation tests make.
std::vector<unsigned char> with_random_bytes(std::vector<unsigned char> bytes, int count, std::size_t first,
                                             std::size_t last, std::mt19937& random);

// Samples encoded as `type` in the given byte order.
std::vector<unsigned char> encode_samples(const std::vector<double>& values, ScalarType type,
                                          bool big_endian);
// zlib (or with `gzip`, gzip) compression of `bytes`.
std::vector<unsigned char> compress(const std::vector<unsigned char>& bytes, bool gzip);

// Expects every voxel of `volume` to equal grid.value(...) + offset, and the dimensions to match.
void expect_grid(const Volume& volume, const Grid& grid, double offset = 0.0);

const std::vector<ScalarType>& all_scalar_types();
// The format libraries' codes for `type`: teem's nrrdType and nifticlib's DT_ datatype.
int teem_type(ScalarType type);
int nifti_datatype(ScalarType type);

// Runs `load` and expects a VolumeLoadError whose message contains every one of `parts`.
void expect_load_error(const std::string& path, const std::vector<std::string>& parts,
                       const LoadOptions& options = {});

}  // namespace vs::test
