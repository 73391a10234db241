// A rectangle of an image as it travels in an "image" frame: float RGB or 8-bit sRGB, row by
// row, zlib-compressed (lossless); the header says which and how big.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/image.h"

namespace vs::server {

enum class PixelFormat {
    float_rgb,  // "f32": three little-endian IEEE floats per pixel, exact
    srgb8,      // "srgb8": round(255 clamp(x, 0, 1)) per channel, as 8-bit image files hold it
};

const char* to_string(PixelFormat format);
std::optional<PixelFormat> parse_pixel_format(const std::string& name);

// The header fields ("rect", "width", "height", "format", "compression", "raw_bytes") and
// the compressed payload of `rect` of `image`.
struct EncodedPatch {
    nlohmann::json fields;
    std::vector<std::uint8_t> payload;
};
EncodedPatch encode_patch(const Image& image, const Rect& rect, PixelFormat format);

// Paints a received patch into `image`, which it (re)sizes to the header's width and height
// when they differ. Throws std::runtime_error for a header or payload that does not decode.
void paint_patch(const nlohmann::json& header, const std::vector<std::uint8_t>& payload, Image& image);

}  // namespace vs::server
