// Statistics read off a volume's value histogram: percentiles and the share of voxels in a band.
#pragma once

#include <cstdint>
#include <vector>

#include "core/volume/volume.h"

namespace vs {

// The value below which `fraction` of the voxels lie, to within one bin of `bins` (equal bins
// over `range`, as Volume::histogram gives). The bin's lower edge is reported: integer data
// sits exactly there, so a volume of zeros reports 0, not 0.01.
double histogram_percentile(const std::vector<std::uint64_t>& bins, double fraction, ValueRange range);

// The fraction of voxels whose bin lies in [lo, hi] (bins whose centre is inside the band).
double histogram_fraction(const std::vector<std::uint64_t>& bins, ValueRange range, double lo, double hi);

// Otsu's threshold between the two classes the histogram splits into best (background and
// object), as the lower edge of the first bin of the upper class.
double otsu_threshold(const std::vector<std::uint64_t>& bins, ValueRange range);

// The bin count percentiles and band fractions are read from (fine enough for 12-bit CT).
inline constexpr int kStatsBins = 4096;

}  // namespace vs
