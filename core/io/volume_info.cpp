// describe_volume(): the --info summary, built from the volume's cached histogram.
#include "core/io/volume_info.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/io/loader_support.h"
#include "core/io/mapped_voxels.h"
#include "core/maps/map_choice.h"
#include "core/util/memory_budget.h"
#include "core/volume/value_stats.h"

namespace vs {

namespace {

constexpr int kCoarseBins = 16;   // the bar shown to the user

// One character per coarse bin, its height on a log scale so small populations still show.
std::string histogram_bar(const std::vector<std::uint64_t>& fine) {
    std::array<std::uint64_t, kCoarseBins> coarse{};
    for (std::size_t b = 0; b < fine.size(); ++b) coarse[b * kCoarseBins / fine.size()] += fine[b];
    const std::uint64_t peak = *std::max_element(coarse.begin(), coarse.end());
    static const char kLevels[] = " .:-=+*#@";
    constexpr int kTop = int(sizeof kLevels) - 2;
    std::string bar;
    for (const auto count : coarse) {
        int level = 0;
        if (count > 0)
            level = 1 + int(std::floor((kTop - 1) * std::log1p(double(count)) / std::log1p(double(peak))));
        bar += kLevels[std::clamp(level, 0, kTop)];
    }
    return bar;
}

// Where the grid sits in world space (LPS mm; core/README.md, Coordinates), and the modality.
std::string geometry_lines(const Volume& volume) {
    std::ostringstream out;
    out << std::setprecision(6);
    const PhysicalSpace& space = volume.physical_space();
    // Adding 0 turns a -0 (from a sign flip in the reader) into 0 for printing.
    const glm::dvec3 o = space.origin + 0.0;
    out << "origin:      " << o.x << ", " << o.y << ", " << o.z << " (LPS mm, first voxel's centre)\n";
    const char* axis_names[] = {"i", "j", "k"};
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 d = space.directions[a] + 0.0;
        out << (a == 0 ? "directions:  " : "             ") << axis_names[a] << " -> " << d.x << ", " << d.y << ", "
            << d.z << "\n";
    }
    out << "orientation: " << orientation_code(space)
        << (space.anatomical ? " (patient space from the file)" : " (the file states no patient orientation)")
        << "\n"
        << "modality:    " << (volume.modality().empty() ? "unknown" : volume.modality()) << "\n"
        << "units:       " << decide_value_units(volume).why << "\n";
    return out.str();
}

// How the voxels are held: their storage type, and mapped from the file or read into memory.
std::string storage_line(const Volume& volume) {
    const VoxelStorage& voxels = volume.voxels();
    std::ostringstream out;
    out << "storage:     " << storage_type_name(voxels.type()) << " voxels, ";
    if (const auto map = io::mapped_file_of(volume))
        out << "mapped from " << map->path() << " (the page cache holds them)\n";
    else
        out << "read into memory\n";
    return out.str();
}

// What rendering it keeps resident, the figure the memory check before loading uses.
std::string resident_line(const Volume& volume) {
    const std::uint64_t voxels = volume.voxel_count();
    const StorageType type = volume.voxels().type();
    const std::uint64_t per_voxel = io::resident_bytes_per_voxel(type, voxels, available_memory_bytes());
    const std::uint64_t value_bytes = storage_type_size(type);
    std::ostringstream out;
    out << "resident:    " << per_voxel << " bytes per voxel to render (" << value_bytes << " for the voxels";
    if (per_voxel > value_bytes)
        out << ", " << io::kCellBytesPerVoxel << " for the compact value and gradient cells";
    else
        out << "; no gradient cells at this size: gradients are computed from the voxels";
    out << "), " << std::fixed << std::setprecision(1) << double(voxels * per_voxel) / (1024.0 * 1024.0)
        << " MB, besides the sample cache\n";
    return out.str();
}

}  // namespace

std::string describe_volume(const Volume& volume) {
    std::ostringstream out;
    out << std::setprecision(6);
    const auto spacing = volume.spacing();
    const auto extent = volume.world_extent();
    const ValueRange range = volume.range();
    out << "name:        " << volume.name() << "\n"
        << "dimensions:  " << volume.nx() << " x " << volume.ny() << " x " << volume.nz() << " ("
        << volume.voxel_count() << " voxels)\n"
        << "source type: " << scalar_type_name(volume.source_type()) << "\n"
        << "spacing:     " << spacing.x << ", " << spacing.y << ", " << spacing.z << " (extent "
        << extent.x << " x " << extent.y << " x " << extent.z << ")\n"
        << geometry_lines(volume)
        << "value range: " << range.min << " .. " << range.max << "\n"
        << "non-finite:  " << volume.non_finite_count() << " voxels (replaced by the minimum)\n";
    out << storage_line(volume) << resident_line(volume);
    const auto fine = volume.histogram(kStatsBins);
    out << "percentiles:";
    for (const double p : {0.01, 0.25, 0.5, 0.75, 0.99})
        out << " p" << int(p * 100) << "=" << histogram_percentile(fine, p, range);
    out << "\n"
        << "histogram:   |" << histogram_bar(fine) << "| " << kCoarseBins << " bins from "
        << range.min << " to " << range.max << " (log scale)\n";
    for (const std::string& note : volume.notes()) out << "note:        " << note << "\n";
    return out.str();
}

}  // namespace vs
