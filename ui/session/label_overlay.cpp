// Outline and fill pixels of the slicer's label layer.
#include "label_overlay.h"

#include <algorithm>
#include <cmath>

namespace vs::ui {
namespace {

std::uint32_t rgba(glm::vec3 c, double alpha) {
    auto byte = [](double v) { return std::uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return byte(c.x) | byte(c.y) << 8 | byte(c.z) << 16 | byte(alpha) << 24;
}

}  // namespace

std::vector<std::uint32_t> label_overlay_pixels(const std::vector<std::uint16_t>& labels, int w, int h,
                                                const LabelLookup& lookup, SlicerLabelStyle style, double opacity,
                                                int selected) {
    std::vector<std::uint32_t> pixels(labels.size(), 0u);
    if (style == SlicerLabelStyle::off || w <= 0 || h <= 0 || labels.size() != std::size_t(w) * std::size_t(h))
        return pixels;
    auto at = [&](int x, int y) -> int {
        return x < 0 || y < 0 || x >= w || y >= h ? -1 : labels[std::size_t(y) * std::size_t(w) + std::size_t(x)];
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int value = at(x, y);
            if (value == 0) continue;
            const LabelLook look = lookup.look(std::uint16_t(value));
            if (!look.visible) continue;
            const bool edge = at(x - 1, y) != value || at(x + 1, y) != value || at(x, y - 1) != value || at(x, y + 1) != value;
            const bool chosen = value == selected;
            double alpha = 0.0;
            if (style == SlicerLabelStyle::fill || chosen) alpha = opacity;
            if (edge && (style == SlicerLabelStyle::outline || chosen)) alpha = chosen ? 1.0 : std::max(alpha, opacity);
            if (alpha > 0.0) pixels[std::size_t(y) * std::size_t(w) + std::size_t(x)] = rgba(look.colour, alpha);
        }
    return pixels;
}

}  // namespace vs::ui
