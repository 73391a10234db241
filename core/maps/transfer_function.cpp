// Colour keys, opacity points and their interpolation (linear, monotone cubic, Oklab).
#include "transfer_function.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/maps/map_resolve.h"

namespace vs {

glm::dvec3 linear_srgb_to_oklab(glm::dvec3 c) {
    const double l = std::cbrt(0.4122214708 * c.x + 0.5363325363 * c.y + 0.0514459929 * c.z);
    const double m = std::cbrt(0.2119034982 * c.x + 0.6806995451 * c.y + 0.1073969566 * c.z);
    const double s = std::cbrt(0.0883024619 * c.x + 0.2817188376 * c.y + 0.6299787005 * c.z);
    return {0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
            1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
            0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s};
}

glm::dvec3 oklab_to_linear_srgb(glm::dvec3 lab) {
    const double l = lab.x + 0.3963377774 * lab.y + 0.2158037573 * lab.z;
    const double m = lab.x - 0.1055613458 * lab.y - 0.0638541728 * lab.z;
    const double s = lab.x - 0.0894841775 * lab.y - 1.2914855480 * lab.z;
    const double l3 = l * l * l, m3 = m * m * m, s3 = s * s * s;
    return {4.0767416621 * l3 - 3.3077115913 * m3 + 0.2309699292 * s3,
            -1.2684380046 * l3 + 2.6097574011 * m3 - 0.3413193965 * s3,
            -0.0041960863 * l3 - 0.7034186147 * m3 + 1.7076147010 * s3};
}

namespace {

// Sorts by value and keeps, of entries sharing a value, the last given.
template <class T>
std::vector<T> sorted_unique(std::vector<T> items) {
    std::stable_sort(items.begin(), items.end(),
                     [](const T& a, const T& b) { return a.value < b.value; });
    std::vector<T> out;
    for (const T& item : items) {
        if (!out.empty() && out.back().value == item.value)
            out.back() = item;
        else
            out.push_back(item);
    }
    return out;
}

// Index i of the segment [x_i, x_{i+1}] holding v, for v strictly inside the ends.
template <class T>
std::size_t segment_of(const std::vector<T>& items, double v) {
    auto it = std::upper_bound(items.begin(), items.end(), v,
                               [](double x, const T& item) { return x < item.value; });
    return std::size_t(it - items.begin()) - 1;
}

glm::dvec3 clamp01(glm::dvec3 c) { return glm::clamp(c, glm::dvec3(0.0), glm::dvec3(1.0)); }

// Colour keys are display (sRGB-encoded) values; Oklab is defined on linear light.
double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double srgb_encode(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }
glm::dvec3 display_to_oklab(glm::dvec3 c) {
    return linear_srgb_to_oklab({srgb_decode(c.x), srgb_decode(c.y), srgb_decode(c.z)});
}
glm::dvec3 oklab_to_display(glm::dvec3 lab) {
    const glm::dvec3 c = clamp01(oklab_to_linear_srgb(lab));
    return {srgb_encode(c.x), srgb_encode(c.y), srgb_encode(c.z)};
}

}  // namespace

ColourFunction::ColourFunction(const ColourMapSettings& settings, ValueRange range)
    : keys_(sorted_unique(resolved_keys(settings, range))), space_(settings.space) {
    if (keys_.empty()) keys_ = {{range.min, glm::dvec3(0.0)}, {range.max, glm::dvec3(1.0)}};
    for (ColourKey& k : keys_) k.rgb = clamp01(k.rgb);
}

glm::dvec3 ColourFunction::operator()(double v) const {
    if (!(v > keys_.front().value)) return keys_.front().rgb;
    if (v >= keys_.back().value) return keys_.back().rgb;
    const std::size_t i = segment_of(keys_, v);
    const ColourKey& a = keys_[i];
    const ColourKey& b = keys_[i + 1];
    const double f = (v - a.value) / (b.value - a.value);
    if (space_ == ColourSpace::rgb) return a.rgb + (b.rgb - a.rgb) * f;
    const glm::dvec3 la = display_to_oklab(a.rgb), lb = display_to_oklab(b.rgb);
    return oklab_to_display(la + (lb - la) * f);
}

OpacityFunction::OpacityFunction(const OpacityMapSettings& settings, ValueRange range)
    : points_(sorted_unique(resolved_points(settings, range))), interpolation_(settings.interpolation) {
    if (points_.empty()) points_ = {{range.min, 0.0}, {range.max, 1.0}};
    for (OpacityPoint& p : points_) p.alpha = std::isfinite(p.alpha) ? std::clamp(p.alpha, 0.0, 1.0) : 0.0;
    // Fritsch-Carlson tangents: zero at local extrema and limited so the cubic stays monotone
    // between every pair of points, hence within their [min, max].
    const std::size_t n = points_.size();
    slopes_.assign(n, 0.0);
    if (n < 2) return;
    std::vector<double> secant(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i)
        secant[i] = (points_[i + 1].alpha - points_[i].alpha) / (points_[i + 1].value - points_[i].value);
    slopes_[0] = secant[0];
    slopes_[n - 1] = secant[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i)
        slopes_[i] = secant[i - 1] * secant[i] <= 0.0 ? 0.0 : 0.5 * (secant[i - 1] + secant[i]);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        if (secant[i] == 0.0) {
            slopes_[i] = slopes_[i + 1] = 0.0;
            continue;
        }
        const double a = slopes_[i] / secant[i], b = slopes_[i + 1] / secant[i];
        const double h = a * a + b * b;
        if (h > 9.0) {
            const double t = 3.0 / std::sqrt(h);
            slopes_[i] = t * a * secant[i];
            slopes_[i + 1] = t * b * secant[i];
        }
    }
}

double OpacityFunction::operator()(double v) const {
    if (!(v > points_.front().value)) return points_.front().alpha;
    if (v >= points_.back().value) return points_.back().alpha;
    const std::size_t i = segment_of(points_, v);
    const OpacityPoint& a = points_[i];
    const OpacityPoint& b = points_[i + 1];
    const double h = b.value - a.value;
    const double t = (v - a.value) / h;
    double y;
    if (interpolation_ == OpacityInterpolation::linear) {
        y = a.alpha + (b.alpha - a.alpha) * t;
    } else {
        const double t2 = t * t, t3 = t2 * t;
        y = (2 * t3 - 3 * t2 + 1) * a.alpha + (t3 - 2 * t2 + t) * h * slopes_[i] +
            (-2 * t3 + 3 * t2) * b.alpha + (t3 - t2) * h * slopes_[i + 1];
    }
    // Rounding alone may step a hair outside the neighbours' range; never outside [0,1].
    return std::clamp(y, std::min(a.alpha, b.alpha), std::max(a.alpha, b.alpha));
}

ClassificationTable::ClassificationTable(const ColourFunction& colour,
                                         const OpacityFunction& opacity, ValueRange range)
    : min_(range.min),
      scale_(range.span() > 0 ? float((kSize - 1) / double(range.span())) : 0.0f),
      entries_(kSize),
      opaque_prefix_(kSize + 1, 0) {
    for (int i = 0; i < kSize; ++i) {
        const double v = range.min + double(range.span()) * i / (kSize - 1);
        entries_[i] = glm::vec4(glm::vec3(colour(v)), float(opacity(v)));
        opaque_prefix_[i + 1] = opaque_prefix_[i] + (entries_[i].w > 0.0f ? 1 : 0);
    }
}

void ClassificationTable::cover_opaque_of(const ClassificationTable& other) {
    std::vector<int> prefix(kSize + 1, 0);
    for (int i = 0; i < kSize; ++i) {
        const bool opaque = opaque_prefix_[i + 1] > opaque_prefix_[i] || other.entries_[i].w > 0.0f;
        prefix[i + 1] = prefix[i] + (opaque ? 1 : 0);
    }
    opaque_prefix_ = std::move(prefix);
}

ClassificationTable::ClassificationTable(const ColourMapSettings& colour, const OpacityMapSettings& opacity,
                                         ValueRange range)
    : ClassificationTable(ColourFunction(colour, range), OpacityFunction(opacity, range), range) {}

}  // namespace vs
