// Building the pre-integration tables from prefix integrals of the classification.
#include "preintegration.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/vector_relational.hpp>

namespace vs {
namespace {

// Opacity 1 per dt0 is infinite extinction: capped (extinction 16 per dt0) so means stay finite.
constexpr double kMaxOpacity = 1.0 - 1e-7;

// The parts a segment's colour integral is split into (see build_preintegration).
constexpr int kParts = 4;

double extinction(double a) { return -std::log1p(-std::min(std::max(a, 0.0), kMaxOpacity)); }

// A residual entry below this in every channel is taken as zero, so that the lanes skip the
// residual for chunks whose values see none (where the maps are linear within a node, the
// residual is the table's own rounding, well below this).
constexpr float kResidualFloor = 1.0f / 1024.0f;

// A table's residual at every classification entry k, `classification(k)` minus the table's
// bilinear read at (v_k, v_k), its trapezoid integral and the count of nonzero entries.
template <class Classification>
void fill_residual(PairTable& t, int size, double to_fine, Classification classification) {
    constexpr int fine = ClassificationTable::kSize;
    t.residual.assign(std::size_t(fine), glm::vec4(0.0f));
    t.residual_integral.assign(std::size_t(fine), glm::vec4(0.0f));
    t.nonzero_before.assign(std::size_t(fine) + 1, 0);
    glm::dvec4 sum(0.0), last(0.0);
    for (int k = 0; k < fine; ++k) {
        const float x = float(std::min(k / to_fine, double(size - 1)));
        glm::vec4 r = classification(k) - t.bilinear(size, x, x);
        const bool zero = glm::all(glm::lessThan(glm::abs(r), glm::vec4(kResidualFloor)));
        if (zero) r = glm::vec4(0.0f);
        const glm::dvec4 rd(r);
        if (k > 0) sum += 0.5 * (last + rd);
        last = rd;
        t.residual[std::size_t(k)] = r;
        t.residual_integral[std::size_t(k)] = glm::vec4(sum);
        t.nonzero_before[std::size_t(k) + 1] = t.nonzero_before[std::size_t(k)] + (zero ? 0 : 1);
    }
}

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
    // The prefix integrals at a continuous fine index x.
    struct Prefix {
        double tau;
        glm::dvec3 colour;
    };
    auto prefix_at = [&](double x) {
        const int k = std::min(int(x), fine - 2);
        const double f = x - k;
        const std::size_t a = std::size_t(k), b = a + 1;
        // The integral of the linear integrand from entry k to x.
        const double w0 = f - 0.5 * f * f, w1 = 0.5 * f * f;
        return Prefix{prefix_tau[a] + w0 * tau[a] + w1 * tau[b], prefix_colour[a] + w0 * colour_tau[a] + w1 * colour_tau[b]};
    };
    out.size = size;
    out.equivalent.pairs.resize(std::size_t(size) * size);
    out.interior.pairs.resize(std::size_t(size) * size);
    out.min = range.min;
    out.scale = range.span() > 0 ? float((size - 1) / double(range.span())) : 0.0f;
    out.node_span = float(double(range.span()) / (size - 1));
    const double to_fine = double(fine - 1) / (size - 1);
    for (int f = 0; f < size; ++f) {
        const double xf = f * to_fine;
        for (int b = 0; b < size; ++b) {
            const std::size_t at = std::size_t(f) * size + std::size_t(b);
            const double xb = b * to_fine;
            glm::vec4 e = table.lookup(float(double(range.min) + double(range.span()) * f / (size - 1)));
            if (b != f) {
                // The segment in kParts parts, each with its optical depth and extinction-
                // weighted colour, composited front to back: the colour of the parts behind
                // is seen through those in front (one part alone would weigh them equally).
                Prefix front = prefix_at(xf);
                const Prefix back = prefix_at(xb);
                glm::dvec3 rgb(0.0);
                double trans = 1.0;
                for (int part = 1; part <= kParts; ++part) {
                    const Prefix next = part == kParts ? back : prefix_at(xf + (xb - xf) * part / kParts);
                    const double depth = next.tau - front.tau;  // same sign as xb - xf
                    if (std::abs(depth) > 1e-12) {
                        const double alpha = -std::expm1(-double(exponent) * depth / (xb - xf));
                        rgb += trans * alpha * (next.colour - front.colour) / depth;
                        trans *= 1.0 - alpha;
                    }
                    front = next;
                }
                const double mean = (back.tau - prefix_at(xf).tau) / (xb - xf);
                const double alpha = 1.0 - trans;
                // An interval with no extinction keeps the midpoint's colour.
                const glm::vec4 mid = table.lookup(
                    float(double(range.min) + double(range.span()) * 0.5 * (f + b) / (size - 1)));
                e = glm::vec4(alpha > 1e-12 ? glm::vec3(rgb / alpha) : glm::vec3(mid), float(-std::expm1(-mean)));
            }
            out.equivalent.pairs[at] = e;
            out.interior.pairs[at] = interior_entry(e, gamma0, exponent, grey);
        }
    }
    // The residuals (the classification, and its interior entry, minus the tables' bilinear
    // read at (v, v)) at every classification entry v.
    out.fine_per_node = float(to_fine);
    fill_residual(out.equivalent, size, to_fine, [&](int k) {
        return glm::vec4(rows[4 * k], rows[4 * k + 1], rows[4 * k + 2], rows[4 * k + 3]);
    });
    fill_residual(out.interior, size, to_fine, [&](int k) {
        const glm::vec4 c(rows[4 * k], rows[4 * k + 1], rows[4 * k + 2], rows[4 * k + 3]);
        return interior_entry(c, gamma0, exponent, grey);
    });
}

}  // namespace vs
