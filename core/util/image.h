// A float RGB image, row 0 at the top, and the rectangles the renderer reports as changed.
#pragma once

#include <algorithm>
#include <vector>

#include <glm/vec3.hpp>

namespace vs {

struct Rect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open [x0, x1) x [y0, y1)
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    Rect united(const Rect& o) const {
        if (empty()) return o;
        if (o.empty()) return *this;
        return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
    }
};

struct Image {
    int width = 0, height = 0;
    std::vector<glm::vec3> pixels;
    // Empty, or per pixel the transmittance left behind the colour: a partial image of a
    // data-parallel render (core/parallel/partial_images.h), whose colour is premultiplied over
    // no background and still lets that fraction of whatever lies behind it through.
    std::vector<float> transmittance;

    Image() = default;
    Image(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
        : width(w), height(h), pixels(std::size_t(w) * h, fill) {}
    glm::vec3& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
    const glm::vec3& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
    Rect bounds() const { return {0, 0, width, height}; }
    bool partial() const { return !transmittance.empty(); }
};

// Root-mean-square and maximum absolute difference over all channels of two equal-size images.
struct ImageError {
    double rmse = 0.0;
    double max_abs = 0.0;
};
ImageError compare_images(const Image& a, const Image& b);

}  // namespace vs
