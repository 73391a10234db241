// Dirty-rectangle uploads of float RGB images.
#include "image_texture.h"

#include "ui/gl.h"

namespace vs::ui {

ImageTexture::ImageTexture() {
    GLuint id = 0;
    glGenTextures(1, &id);
    id_ = id;
    glBindTexture(GL_TEXTURE_2D, id_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

ImageTexture::~ImageTexture() {
    const GLuint id = id_;
    glDeleteTextures(1, &id);
}

void ImageTexture::upload(const Image& image, Rect dirty) {
    if (image.width <= 0 || image.height <= 0) return;
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (image.width != width_ || image.height != height_) {
        width_ = image.width;
        height_ = image.height;
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, width_, height_, 0, GL_RGB, GL_FLOAT, image.pixels.data());
        return;
    }
    const Rect r{std::max(dirty.x0, 0), std::max(dirty.y0, 0), std::min(dirty.x1, width_), std::min(dirty.y1, height_)};
    if (r.empty()) return;
    // Row 0 of the image is row 0 of the texture; the views flip with texture coordinates.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, image.width);
    glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.width(), r.height(), GL_RGB, GL_FLOAT,
                    &image.pixels[std::size_t(r.y0) * image.width + r.x0]);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

}  // namespace vs::ui
