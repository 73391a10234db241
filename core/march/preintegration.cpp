// Building the pre-integration tables from prefix integrals of the classification.
#include "preintegration.h"

#include <glm/gtc/type_ptr.hpp>

namespace vs {
namespace {

// Opacity 1 per dt0 is infinite extinction: capped (extinction 16 per dt0) so means stay finite.
constexpr double kMaxOpacity = 1.0 - 1e-7;

double extinction(double a) { return -std::log1p(-std::min(std::max(a, 0.0), kMaxOpacity)); }

}  // namespace

void build_preintegration(const ClassificationTable& table, ValueRange range, float gamma0, float exponent,
                          bool grey, PreintegrationTable& out, int size) {
    constexpr int fine = ClassificationTable::kSize;
    const float* rows = table.raw();
    // Per fine entry k the extinction tau_k and colour * tau_k; their integrals over the fine
    // index, the integrand linear between entries (the table's own interpolation), as prefix
    // sums at the entries.
    std::vector<double> tau(fine), prefix_tau(fine, 0.0);
    std::vector<glm::dvec3> colour_tau(fine), prefix_colour(fine, glm::dvec3(0.0));
    for (int k = 0; k < fine; ++k) {
        const float* p = rows + 4 * k;
        tau[std::size_t(k)] = extinction(p[3]);
        colour_tau[std::size_t(k)] = glm::dvec3(p[0], p[1], p[2]) * tau[std::size_t(k)];
        if (k > 0) {
            prefix_tau[std::size_t(k)] = prefix_tau[std::size_t(k - 1)] + 0.5 * (tau[std::size_t(k - 1)] + tau[std::size_t(k)]);
            prefix_colour[std::size_t(k)] =
                prefix_colour[std::size_t(k - 1)] + 0.5 * (colour_tau[std::size_t(k - 1)] + colour_tau[std::size_t(k)]);
        }
    }
    // The prefix integrals at each node's continuous fine index, and the node's own entry.
    const std::size_t nodes = std::size_t(size);
    std::vector<double> node_tau(nodes), node_x(nodes);
    std::vector<glm::dvec3> node_colour(nodes);
    std::vector<glm::vec4> node_entry(nodes);
    for (int i = 0; i < size; ++i) {
        const double x = double(i) * (fine - 1) / (size - 1);
        const int k = std::min(int(x), fine - 2);
        const double f = x - k;
        const std::size_t a = std::size_t(k), b = a + 1;
        // The integral of the linear integrand from entry k to x.
        const double w0 = f - 0.5 * f * f, w1 = 0.5 * f * f;
        node_tau[std::size_t(i)] = prefix_tau[a] + w0 * tau[a] + w1 * tau[b];
        node_colour[std::size_t(i)] = prefix_colour[a] + w0 * colour_tau[a] + w1 * colour_tau[b];
        node_x[std::size_t(i)] = x;
        const glm::vec4 lo = glm::make_vec4(rows + 4 * k), hi = glm::make_vec4(rows + 4 * (k + 1));
        node_entry[std::size_t(i)] = lo + (hi - lo) * float(f);
    }
    out.size = size;
    out.equivalent.resize(std::size_t(size) * size);
    out.interior.resize(std::size_t(size) * size);
    out.min = range.min;
    out.scale = range.span() > 0 ? float((size - 1) / double(range.span())) : 0.0f;
    out.node_span = float(double(range.span()) / (size - 1));
    for (int f = 0; f < size; ++f) {
        for (int b = 0; b < size; ++b) {
            const std::size_t at = std::size_t(f) * size + std::size_t(b);
            glm::vec4 e = node_entry[std::size_t(f)];
            if (b != f) {
                const double depth = node_tau[std::size_t(b)] - node_tau[std::size_t(f)];
                const double mean = depth / (node_x[std::size_t(b)] - node_x[std::size_t(f)]);
                // Both differences change sign together (the integrands are >= 0), so the
                // ratios are positive; an interval with no extinction keeps the midpoint's colour.
                const glm::vec4 mid = table.lookup(
                    float(double(range.min) + double(range.span()) * 0.5 * (f + b) / (size - 1)));
                const glm::dvec3 rgb =
                    std::abs(depth) > 1e-12 ? (node_colour[std::size_t(b)] - node_colour[std::size_t(f)]) / depth
                                            : glm::dvec3(mid);
                e = glm::vec4(glm::vec3(rgb), float(-std::expm1(-mean)));
            }
            out.equivalent[at] = e;
            out.interior[at] = interior_entry(e, gamma0, exponent, grey);
        }
    }
}

}  // namespace vs
