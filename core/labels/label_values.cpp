// integer_labels: one parallel pass finds the range and any non-integer voxel, a second narrows.
#include "core/labels/label_values.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

#include "core/labels/label_volume.h"
#include "core/util/parallel_for.h"

namespace vs {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// What one slice holds: its smallest and largest value and its first voxel with a fraction.
struct SliceValues {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    std::size_t first_fraction = kNone;
};

std::string voxel_name(const Volume& file, std::size_t index) {
    const std::size_t nx = std::size_t(file.nx()), ny = std::size_t(file.ny());
    std::ostringstream out;
    out << "voxel (" << index % nx << ", " << (index / nx) % ny << ", " << index / (nx * ny) << ")";
    return out.str();
}

// The first voxel (in file order) whose value equals `value`.
std::size_t first_voxel_equal(const Volume& file, double value) {
    return file.voxels().visit([&](const auto* v) {
        for (std::size_t n = 0; n < file.voxel_count(); ++n)
            if (double(v[n]) == value) return n;
        return std::size_t(0);
    });
}

}  // namespace

VoxelStorage integer_labels(const Volume& file, const std::string& path) {
    if (file.non_finite_count() > 0)
        throw LabelError(path + ": " + std::to_string(file.non_finite_count()) +
                         " voxels are not finite numbers (NaN or infinity); a label map holds integer labels");
    const std::size_t slice = std::size_t(file.nx()) * std::size_t(file.ny());
    std::vector<SliceValues> slices(std::size_t(file.nz()));
    file.voxels().visit([&](const auto* v) {
        parallel_for(0, file.nz(), [&](int k) {
            SliceValues s;
            const std::size_t first = std::size_t(k) * slice;
            for (std::size_t n = first; n < first + slice; ++n) {
                const double value = double(v[n]);
                s.min = std::min(s.min, value);
                s.max = std::max(s.max, value);
                if constexpr (std::is_floating_point_v<std::remove_cvref_t<decltype(*v)>>)
                    if (s.first_fraction == kNone && value != std::floor(value)) s.first_fraction = n;
            }
            slices[std::size_t(k)] = s;
        });
    });
    SliceValues all;
    for (const SliceValues& s : slices) {
        all.min = std::min(all.min, s.min);
        all.max = std::max(all.max, s.max);
        if (all.first_fraction == kNone) all.first_fraction = s.first_fraction;
    }
    if (all.first_fraction != kNone) {
        std::ostringstream value;
        value.precision(9);
        value << file.voxels().at(all.first_fraction);
        throw LabelError(path + ": " + voxel_name(file, all.first_fraction) + " holds " + value.str() +
                         ", not an integer: a label map holds integer labels (is this an image rather than "
                         "a segmentation?)");
    }
    if (all.min < 0.0)
        throw LabelError(path + ": " + voxel_name(file, first_voxel_equal(file, all.min)) +
                         " holds the negative label " + std::to_string(std::llround(all.min)) +
                         "; labels run from 0 (background) to 65535");
    if (all.max > 65535.0)
        throw LabelError(path + ": " + voxel_name(file, first_voxel_equal(file, all.max)) + " holds label " +
                         std::to_string(std::llround(all.max)) +
                         ": a huge label count; labels run from 0 (background) to 65535");

    if (file.voxels().type() == StorageType::u8) return file.voxels();
    const bool narrow = all.max <= 255.0;
    VoxelStorage labels = VoxelStorage::allocate(narrow ? StorageType::u8 : StorageType::u16, file.voxel_count());
    const auto narrow_into = [&](auto* out) {
        file.voxels().visit([&](const auto* v) {
            using Out = std::remove_pointer_t<decltype(out)>;
            parallel_for(0, file.nz(), [&](int k) {
                const std::size_t first = std::size_t(k) * slice;
                for (std::size_t n = first; n < first + slice; ++n) out[n] = Out(v[n]);
            });
        });
    };
    if (narrow) narrow_into(labels.mutable_as<std::uint8_t>());
    else narrow_into(labels.mutable_as<std::uint16_t>());
    return labels;
}

}  // namespace vs
