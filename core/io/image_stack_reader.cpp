// Image stacks through OpenImageIO: a multi-page TIFF, or a folder of numbered 2D images.
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <sstream>

#include "core/io/folder_listing.h"
#include "core/io/format_readers.h"

namespace vs::io {

namespace {

using OIIO::TypeDesc;

// The file's own sample type. Half floats are read as float32, the closest ScalarType.
bool scalar_type_from_oiio(TypeDesc format, ScalarType& type, TypeDesc& read_as) {
    read_as = format;
    switch (format.basetype) {
        case TypeDesc::UINT8: type = ScalarType::u8; return true;
        case TypeDesc::INT8: type = ScalarType::i8; return true;
        case TypeDesc::UINT16: type = ScalarType::u16; return true;
        case TypeDesc::INT16: type = ScalarType::i16; return true;
        case TypeDesc::UINT32: type = ScalarType::u32; return true;
        case TypeDesc::INT32: type = ScalarType::i32; return true;
        case TypeDesc::HALF: read_as = TypeDesc::FLOAT; type = ScalarType::f32; return true;
        case TypeDesc::FLOAT: type = ScalarType::f32; return true;
        case TypeDesc::DOUBLE: type = ScalarType::f64; return true;
        default: return false;
    }
}

std::string oiio_error(const OIIO::ImageInput* input) {
    std::string message = input ? input->geterror() : OIIO::geterror();
    while (!message.empty() && message.back() == '\n') message.pop_back();
    return message.empty() ? "unknown OpenImageIO error" : message;
}

struct StackLayout {
    int width = 0, height = 0;
    ScalarType type = ScalarType::u8;
    TypeDesc read_as;
    std::string first_file;
};

// Appends one 2D image (the current subimage of `input`) to `values`, as raw samples of the
// file's own type converted through convert_samples — OIIO's float conversion would
// normalise integers to [0,1] and lose the data's real values. Colour images are read by
// their first channel, which is the grey value of the greyscale-as-RGB slices scanners write.
void append_image(const LoadContext& ctx, OIIO::ImageInput& input, int subimage,
                  const std::string& file, StackLayout& layout, std::vector<float>& values) {
    const OIIO::ImageSpec& spec = input.spec();
    if (spec.depth > 1) ctx.fail_in(file, "volume images (depth > 1) are not read as slices");
    ScalarType type{};
    TypeDesc read_as;
    if (!scalar_type_from_oiio(spec.format, type, read_as))
        ctx.fail_in(file, std::string("unsupported pixel type ") + spec.format.c_str());
    if (layout.first_file.empty()) {
        checked_voxel_count(ctx, spec.width, spec.height, 1);
        layout = {spec.width, spec.height, type, read_as, file};
    } else if (spec.width != layout.width || spec.height != layout.height || type != layout.type) {
        std::ostringstream m;
        m << "mixed image sizes or types: " << display_name(layout.first_file) << " is "
          << layout.width << "x" << layout.height << " " << scalar_type_name(layout.type) << ", "
          << display_name(file) << (subimage > 0 ? " page " + std::to_string(subimage + 1) : "")
          << " is " << spec.width << "x" << spec.height << " " << scalar_type_name(type);
        ctx.fail(m.str());
    }
    const std::size_t slices_after = values.size() / (std::size_t(layout.width) * std::size_t(layout.height)) + 1;
    checked_voxel_count(ctx, layout.width, layout.height, std::int64_t(slices_after));
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
    std::vector<unsigned char> bytes(pixels * read_as.size());
    if (!input.read_image(subimage, 0, 0, 1, read_as, bytes.data()))
        ctx.fail_in(file, "cannot read image data: " + oiio_error(&input));
    std::vector<float> slice;
    convert_samples(ctx, bytes.data(), pixels, read_as == TypeDesc::FLOAT ? ScalarType::f32 : type,
                    false, slice, 0.0, 0.0);
    values.insert(values.end(), slice.begin(), slice.end());
}

VolumePtr finish(const LoadContext& ctx, const StackLayout& layout, std::vector<float> values) {
    const int depth = int(values.size() / (std::size_t(layout.width) * std::size_t(layout.height)));
    // 2D image formats carry no reliable slice spacing (TIFF resolution is print DPI): unit spacing.
    return make_volume(ctx, layout.width, layout.height, depth, {1.0, 1.0, 1.0}, std::move(values),
                       layout.type);
}

VolumePtr read_multipage(const LoadContext& ctx) {
    regular_file_size(ctx, ctx.path());
    auto input = OIIO::ImageInput::open(ctx.path());
    if (!input) ctx.fail("cannot open image: " + oiio_error(nullptr));
    StackLayout layout;
    std::vector<float> values;
    int pages = 0;
    for (; input->seek_subimage(pages, 0); ++pages) {
        append_image(ctx, *input, pages, ctx.path(), layout, values);
        ctx.progress(0.5);  // the page count is unknown until the end
    }
    // Seeking past the last page fails quietly; a page chain that breaks off (a truncated
    // file) fails with libtiff's "Failed to read directory at offset N", which OIIO passes on.
    // OIIO has no page count to compare against (no "oiio:subimages" for TIFF), so the text
    // is the only signal of a cut-off stack.
    const std::string seek_error = input->geterror();
    if (seek_error.find("directory") != std::string::npos)
        ctx.fail("truncated or corrupt image after page " + std::to_string(pages) + ": " + seek_error);
    if (values.empty()) ctx.fail("image holds no readable pages");
    return finish(ctx, layout, std::move(values));
}

VolumePtr read_folder(const LoadContext& ctx) {
    const auto files = list_slice_files(ctx, ctx.path());
    StackLayout layout;
    std::vector<float> values;
    std::size_t done = 0;
    for (const auto& file : files) {
        // Files OIIO cannot open (notes, checksums) are skipped; a folder of none is an error.
        if (auto input = OIIO::ImageInput::open(file)) append_image(ctx, *input, 0, file, layout, values);
        else (void)OIIO::geterror();  // clear the error so it does not leak into a later message
        ctx.progress(0.95 * double(++done) / double(files.size()));
    }
    if (values.empty()) ctx.fail("folder holds no readable images");
    return finish(ctx, layout, std::move(values));
}

}  // namespace

VolumePtr read_image_stack(const LoadContext& ctx) {
    std::error_code ec;
    return std::filesystem::is_directory(ctx.path(), ec) ? read_folder(ctx) : read_multipage(ctx);
}

}  // namespace vs::io
