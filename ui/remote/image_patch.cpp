// Packing image rectangles for the wire and unpacking them (zlib_bytes compresses them).
#include "image_patch.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "zlib_bytes.h"

namespace vs::server {

using nlohmann::json;

static_assert(std::endian::native == std::endian::little, "the wire's floats are little-endian, as is this host");

const char* to_string(PixelFormat format) { return format == PixelFormat::srgb8 ? "srgb8" : "f32"; }

std::optional<PixelFormat> parse_pixel_format(const std::string& name) {
    if (name == "f32") return PixelFormat::float_rgb;
    if (name == "srgb8") return PixelFormat::srgb8;
    return std::nullopt;
}

namespace {

std::size_t bytes_per_pixel(PixelFormat f) { return f == PixelFormat::srgb8 ? 3 : 3 * sizeof(float); }

std::vector<std::uint8_t> raw_pixels(const Image& image, const Rect& r, PixelFormat format) {
    std::vector<std::uint8_t> raw(std::size_t(r.width()) * r.height() * bytes_per_pixel(format));
    std::uint8_t* out = raw.data();
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
            const glm::vec3& c = image.at(x, y);
            if (format == PixelFormat::srgb8) {
                for (int i = 0; i < 3; ++i) *out++ = std::uint8_t(std::lround(255.0f * std::clamp(c[i], 0.0f, 1.0f)));
            } else {
                std::memcpy(out, &c[0], 3 * sizeof(float));
                out += 3 * sizeof(float);
            }
        }
    return raw;
}

}  // namespace

EncodedPatch encode_patch(const Image& image, const Rect& rect, PixelFormat format) {
    const std::vector<std::uint8_t> raw = raw_pixels(image, rect, format);
    std::vector<std::uint8_t> packed = deflate_bytes(raw);
    return {{{"rect", {rect.x0, rect.y0, rect.x1, rect.y1}},
             {"width", image.width},
             {"height", image.height},
             {"format", to_string(format)},
             {"compression", "zlib"},
             {"raw_bytes", raw.size()}},
            std::move(packed)};
}

void paint_patch(const json& h, const std::vector<std::uint8_t>& payload, Image& image) {
    const int w = h.value("width", 0), hgt = h.value("height", 0);
    const json rect = h.value("rect", json::array());
    const auto format = parse_pixel_format(h.value("format", ""));
    if (w <= 0 || hgt <= 0 || !rect.is_array() || rect.size() != 4 || !format || h.value("compression", "") != "zlib")
        throw std::runtime_error("an image frame's header does not describe a zlib patch of an image");
    const Rect r{rect[0].get<int>(), rect[1].get<int>(), rect[2].get<int>(), rect[3].get<int>()};
    if (r.x0 < 0 || r.y0 < 0 || r.x1 > w || r.y1 > hgt || r.empty())
        throw std::runtime_error("an image frame's rect lies outside its image");
    const std::size_t raw_bytes = std::size_t(r.width()) * r.height() * bytes_per_pixel(*format);
    if (h.value("raw_bytes", std::size_t(0)) != raw_bytes)
        throw std::runtime_error("an image frame's raw_bytes does not match its rect");
    const std::vector<std::uint8_t> raw = inflate_bytes(payload, raw_bytes, "an image frame");
    if (image.width != w || image.height != hgt) image = Image(w, hgt);
    const std::uint8_t* in = raw.data();
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
            glm::vec3& c = image.at(x, y);
            if (*format == PixelFormat::srgb8) {
                for (int i = 0; i < 3; ++i) c[i] = float(*in++) / 255.0f;
            } else {
                std::memcpy(&c[0], in, 3 * sizeof(float));
                in += 3 * sizeof(float);
            }
        }
}

}  // namespace vs::server
