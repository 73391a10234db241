// OpenImageIO output with explicit quantisation (8-bit files are round(255 clamp(x, 0, 1))), written atomically.
#include "image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "core/util/atomic_file.h"

namespace vs {
namespace {

std::string extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// Encodes the whole file in memory, then hands its bytes to the one atomic writer: OpenImageIO
// writing straight to a file reported success for a PNG cut short by a full disk.
std::vector<unsigned char> encode_image(const Image& image, const std::string& path, const std::string& ext) {
    const std::size_t n = image.pixels.size() * 3;
    const float* rgb = &image.pixels[0][0];
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput sink(bytes);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw ImageWriteError("cannot write \"" + path + "\": " + OIIO::geterror());
    auto open_with = [&](OIIO::TypeDesc type) {
        OIIO::ImageSpec spec(image.width, image.height, 3, type);
        spec.attribute("tiff:write_exif", 0);  // libtiff fails to write the Exif block to a stream
        void* proxy = &sink;
        spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        return out->open(path, spec);
    };
    bool ok;
    if (ext == ".exr") {
        ok = open_with(OIIO::TypeDesc::FLOAT) && out->write_image(OIIO::TypeDesc::FLOAT, rgb);
    } else if (ext == ".png") {
        std::vector<std::uint8_t> q(n);
        for (std::size_t i = 0; i < n; ++i)
            q[i] = std::uint8_t(std::lround(255.0f * std::clamp(rgb[i], 0.0f, 1.0f)));
        ok = open_with(OIIO::TypeDesc::UINT8) && out->write_image(OIIO::TypeDesc::UINT8, q.data());
    } else {
        std::vector<std::uint16_t> q(n);
        for (std::size_t i = 0; i < n; ++i)
            q[i] = std::uint16_t(std::lround(65535.0f * std::clamp(rgb[i], 0.0f, 1.0f)));
        ok = open_with(OIIO::TypeDesc::UINT16) && out->write_image(OIIO::TypeDesc::UINT16, q.data());
    }
    const std::string error = ok ? "" : out->geterror();
    ok = out->close() && ok;
    if (!ok || bytes.empty())
        throw ImageWriteError("cannot write \"" + path + "\": " + (error.empty() ? out->geterror() : error));
    return bytes;
}

}  // namespace

bool is_supported_image_path(const std::string& path) {
    const std::string e = extension(path);
    return e == ".png" || e == ".exr" || e == ".tif" || e == ".tiff";
}

std::string encode_image_file(const Image& image, const std::string& path) {
    if (!is_supported_image_path(path))
        throw ImageWriteError("cannot write \"" + path + "\": use a .png, .exr, .tif or .tiff file name");
    const std::vector<unsigned char> bytes = encode_image(image, path, extension(path));
    return std::string(bytes.begin(), bytes.end());
}

void write_image(const Image& image, const std::string& path) {
    const std::string bytes = encode_image_file(image, path);
    try {
        write_file_atomically(path, bytes);
    } catch (const std::runtime_error& e) {
        throw ImageWriteError("\"" + path + "\" " + e.what());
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
