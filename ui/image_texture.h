// A float RGB texture that mirrors a vs::Image, updated one dirty rectangle at a time.
#pragma once

#include <cstdint>

#include "core/util/image.h"

namespace vs::ui {

class ImageTexture {
public:
    ImageTexture();
    ~ImageTexture();
    ImageTexture(const ImageTexture&) = delete;
    ImageTexture& operator=(const ImageTexture&) = delete;

    // Uploads `dirty` of `image` (glTexSubImage2D); a new size reallocates and uploads it all.
    void upload(const Image& image, Rect dirty);
    std::uint32_t id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return width_ == 0; }

private:
    std::uint32_t id_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace vs::ui
