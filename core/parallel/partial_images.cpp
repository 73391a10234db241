// Sort-last compositing of partial images.
#include "partial_images.h"

#include <algorithm>
#include <stdexcept>

namespace vs {

Image empty_partial(int width, int height) {
    Image image(width, height);
    image.transmittance.assign(image.pixels.size(), 1.0f);
    return image;
}

void composite_behind(Image& front, const Image& behind, const Rect& rect) {
    if (front.width != behind.width || front.height != behind.height || !front.partial() || !behind.partial())
        throw std::invalid_argument("composite_behind: partial images of different sizes");
    const int x0 = std::max(rect.x0, 0), y0 = std::max(rect.y0, 0);
    const int x1 = std::min(rect.x1, front.width), y1 = std::min(rect.y1, front.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(front.width) + std::size_t(x);
            const float t = front.transmittance[i];
            front.pixels[i] += behind.pixels[i] * t;
            front.transmittance[i] = t * behind.transmittance[i];
        }
}

Image over_background(const Image& partial, const glm::vec3& background) {
    Image out(partial.width, partial.height);
    for (std::size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = partial.pixels[i] + background * (partial.partial() ? partial.transmittance[i] : 0.0f);
    return out;
}

}  // namespace vs
