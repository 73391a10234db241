// Percentiles, band fractions and Otsu's threshold over an equal-bin histogram.
#include "value_stats.h"

#include <numeric>

namespace vs {
namespace {

std::uint64_t total(const std::vector<std::uint64_t>& bins) {
    return std::accumulate(bins.begin(), bins.end(), std::uint64_t(0));
}

double bin_edge(std::size_t b, std::size_t n, ValueRange range) {
    return range.min + double(range.span()) * double(b) / double(n);
}

}  // namespace

double histogram_percentile(const std::vector<std::uint64_t>& bins, double fraction, ValueRange range) {
    const double target = fraction * double(total(bins));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < bins.size(); ++b) {
        seen += bins[b];
        if (double(seen) >= target && seen > 0) return bin_edge(b, bins.size(), range);
    }
    return range.max;
}

double histogram_fraction(const std::vector<std::uint64_t>& bins, ValueRange range, double lo, double hi) {
    const std::uint64_t n = total(bins);
    if (n == 0) return 0.0;
    std::uint64_t in = 0;
    for (std::size_t b = 0; b < bins.size(); ++b) {
        const double centre = range.min + double(range.span()) * (double(b) + 0.5) / double(bins.size());
        if (centre >= lo && centre <= hi) in += bins[b];
    }
    return double(in) / double(n);
}

double otsu_threshold(const std::vector<std::uint64_t>& bins, ValueRange range) {
    const double n = double(total(bins));
    if (n == 0 || bins.size() < 2) return range.min;
    double sum_all = 0.0;
    for (std::size_t b = 0; b < bins.size(); ++b) sum_all += double(b) * double(bins[b]);
    double w0 = 0.0, sum0 = 0.0, best = -1.0;
    std::size_t best_b = 1;
    for (std::size_t b = 0; b + 1 < bins.size(); ++b) {
        w0 += double(bins[b]);
        sum0 += double(b) * double(bins[b]);
        const double w1 = n - w0;
        if (w0 == 0 || w1 == 0) continue;
        const double m0 = sum0 / w0, m1 = (sum_all - sum0) / w1;
        const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
        if (between > best) {
            best = between;
            best_b = b + 1;
        }
    }
    return bin_edge(best_b, bins.size(), range);
}

}  // namespace vs
