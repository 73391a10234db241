// Image comparison: RMSE and max abs in [0,1] units (core/README.md, Reference mode).
#include "image.h"

#include <cmath>
#include <stdexcept>

namespace vs {

ImageError compare_images(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("compare_images: images differ in size");
    ImageError e;
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double d = std::abs(double(a.pixels[i][c]) - double(b.pixels[i][c]));
            sum += d * d;
            e.max_abs = std::max(e.max_abs, d);
        }
    }
    e.rmse = a.pixels.empty() ? 0.0 : std::sqrt(sum / (3.0 * double(a.pixels.size())));
    return e;
}

}  // namespace vs
