// Log scaling of histogram counts.
#include "histogram_log.h"

#include <algorithm>
#include <cmath>

namespace vs {

std::vector<float> log_histogram(const std::vector<std::uint64_t>& counts) {
    std::vector<float> out(counts.size(), 0.0f);
    const std::uint64_t top = counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
    if (top == 0) return out;
    const double scale = 1.0 / std::log1p(double(top));
    for (std::size_t i = 0; i < counts.size(); ++i) out[i] = float(std::log1p(double(counts[i])) * scale);
    return out;
}

}  // namespace vs
