// Writing rendered images through OpenImageIO: PNG (8-bit), TIFF (16-bit), EXR (float).
#pragma once

#include <stdexcept>
#include <string>

#include "core/util/image.h"

namespace vs {

class ImageWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// True for the extensions write_image accepts (.png, .exr, .tif, .tiff), case-insensitive.
bool is_supported_image_path(const std::string& path);

// The bytes of the image file `path` names, encoded in memory (the extension picks the format);
// 8-bit outputs are round(255 clamp(x, 0, 1)). Throws ImageWriteError.
std::string encode_image_file(const Image& image, const std::string& path);

// encode_image_file, then written atomically (temporary file, then rename).
void write_image(const Image& image, const std::string& path);

// Reads an image back as float RGB (tests and tools).
Image read_image(const std::string& path);

}  // namespace vs
