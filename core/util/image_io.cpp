// OpenImageIO output with explicit quantisation, so 8-bit files are round(255 clamp(x, 0, 1)) exactly.
#include "image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

namespace vs {
namespace {

std::string extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

bool is_supported_image_path(const std::string& path) {
    const std::string e = extension(path);
    return e == ".png" || e == ".exr" || e == ".tif" || e == ".tiff";
}

void write_image(const Image& image, const std::string& path) {
    if (!is_supported_image_path(path))
        throw ImageWriteError("cannot write \"" + path + "\": use a .png, .exr, .tif or .tiff file name");
    const std::string ext = extension(path);
    const std::size_t n = image.pixels.size() * 3;
    const float* rgb = &image.pixels[0][0];
    // The temporary keeps the real extension so OpenImageIO picks the right format.
    const std::filesystem::path target(path);
    const std::filesystem::path tmp =
        target.parent_path() / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + ext);
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw ImageWriteError("cannot write \"" + path + "\": " + OIIO::geterror());
    bool ok;
    if (ext == ".exr") {
        OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
        ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, rgb);
    } else if (ext == ".png") {
        std::vector<std::uint8_t> q(n);
        for (std::size_t i = 0; i < n; ++i)
            q[i] = std::uint8_t(std::lround(255.0f * std::clamp(rgb[i], 0.0f, 1.0f)));
        OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
        ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, q.data());
    } else {
        std::vector<std::uint16_t> q(n);
        for (std::size_t i = 0; i < n; ++i)
            q[i] = std::uint16_t(std::lround(65535.0f * std::clamp(rgb[i], 0.0f, 1.0f)));
        OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT16);
        ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::UINT16, q.data());
    }
    const std::string error = ok ? "" : out->geterror();
    ok = out->close() && ok;
    std::error_code ec;
    if (ok) std::filesystem::rename(tmp, target, ec);
    if (!ok || ec) {
        std::filesystem::remove(tmp, ec);
        throw ImageWriteError("cannot write \"" + path + "\": " + (error.empty() ? ec.message() : error));
    }
}

Image read_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw ImageWriteError("cannot read \"" + path + "\": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> data(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
        throw ImageWriteError("cannot read \"" + path + "\": " + in->geterror());
    Image image(spec.width, spec.height);
    for (std::size_t p = 0; p < image.pixels.size(); ++p)
        for (int c = 0; c < 3; ++c)
            image.pixels[p][c] = data[p * spec.nchannels + std::min(c, spec.nchannels - 1)];
    return image;
}

}  // namespace vs
