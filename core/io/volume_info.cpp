// describe_volume(): the --info summary, built from the volume's cached histogram.
#include "core/io/volume_info.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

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
        << "value range: " << range.min << " .. " << range.max << "\n"
        << "non-finite:  " << volume.non_finite_count() << " voxels (replaced by the minimum)\n";
    const auto fine = volume.histogram(kStatsBins);
    out << "percentiles:";
    for (const double p : {0.01, 0.25, 0.5, 0.75, 0.99})
        out << " p" << int(p * 100) << "=" << histogram_percentile(fine, p, range);
    out << "\n"
        << "histogram:   |" << histogram_bar(fine) << "| " << kCoarseBins << " bins from "
        << range.min << " to " << range.max << " (log scale)\n";
    return out.str();
}

}  // namespace vs
