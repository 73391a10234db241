// Range and histogram over a box of voxels, one row of the box at a time.
#include "box_values.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace vs {
namespace {

void check_box(const Volume& volume, const GridBox& box) {
    const glm::ivec3 d = volume.dims();
    if (box.empty() || box.lo.x < 0 || box.lo.y < 0 || box.lo.z < 0 || box.hi.x > d.x || box.hi.y > d.y ||
        box.hi.z > d.z)
        throw std::invalid_argument("voxel box outside the volume's grid");
}

// Calls row(p, n) for each x-row of `box`: p its first voxel, n its length.
template <class T, class Row>
void for_each_row(const Volume& volume, const T* voxels, const GridBox& box, Row&& row) {
    const std::size_t n = std::size_t(box.hi.x - box.lo.x);
    for (int k = box.lo.z; k < box.hi.z; ++k)
        for (int j = box.lo.y; j < box.hi.y; ++j) row(voxels + volume.index(box.lo.x, j, k), n);
}

}  // namespace

ValueRange box_range(const Volume& volume, const GridBox& box) {
    check_box(volume, box);
    return volume.voxels().visit([&](const auto* p) {
        using T = std::remove_cv_t<std::remove_pointer_t<decltype(p)>>;
        T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
        for_each_row(volume, p, box, [&](const T* row, std::size_t n) {
            for (std::size_t i = 0; i < n; ++i) {  // vectorises: no branch
                lo = std::min(lo, row[i]);
                hi = std::max(hi, row[i]);
            }
        });
        return ValueRange{float(lo), float(hi)};
    });
}

std::vector<std::uint64_t> box_histogram(const Volume& volume, const GridBox& box, ValueRange range, int bins) {
    check_box(volume, box);
    bins = std::clamp(bins, 1, 1 << 16);
    std::vector<std::uint64_t> counts(std::size_t(bins), 0);
    const double span = range.span();
    auto bin_of = [&](double v) {
        const int b = span > 0 ? int((v - range.min) / span * bins) : 0;
        return std::size_t(std::clamp(b, 0, bins - 1));
    };
    volume.voxels().visit([&](const auto* p) {
        using T = std::remove_cv_t<std::remove_pointer_t<decltype(p)>>;
        if constexpr (std::is_integral_v<T>) {
            // Count each integer value once, then bin the at most 65536 values: the same bins
            // as binning every voxel, without a division per voxel of a big scan.
            std::vector<std::uint64_t> per_value(std::size_t(1) << (8 * sizeof(T)), 0);
            constexpr int lowest = std::numeric_limits<T>::lowest();
            for_each_row(volume, p, box, [&](const T* row, std::size_t n) {
                for (std::size_t i = 0; i < n; ++i) per_value[std::size_t(int(row[i]) - lowest)]++;
            });
            for (std::size_t v = 0; v < per_value.size(); ++v)
                if (per_value[v]) counts[bin_of(double(int(v) + lowest))] += per_value[v];
        } else {
            for_each_row(volume, p, box, [&](const T* row, std::size_t n) {
                for (std::size_t i = 0; i < n; ++i) counts[bin_of(double(row[i]))]++;
            });
        }
    });
    return counts;
}

}  // namespace vs
