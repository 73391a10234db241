// Image stacks through OpenImageIO: a multi-page TIFF, or a folder of numbered 2D images.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/util/held_stderr.h"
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

// OpenImageIO's error text, one line: its messages are joined with "; ".
std::string one_line_error(std::string message) {
    while (!message.empty() && message.back() == '\n') message.pop_back();
    for (std::size_t at; (at = message.find('\n')) != std::string::npos;) message.replace(at, 1, "; ");
    return message;
}

std::string oiio_error(const OIIO::ImageInput* input) {
    const std::string message = one_line_error(input ? input->geterror() : OIIO::geterror());
    return message.empty() ? "unknown OpenImageIO error" : message;
}

struct StackLayout {
    int width = 0, height = 0;
    ScalarType type = ScalarType::u8;
    TypeDesc read_as;
    std::string first_file;
    int channels = 1;
};

// No image compression used in TIFF and the other stack formats packs more than this many
// bytes into one: deflate stops near 1032:1, LZW's 12-bit codes near 2730:1, PackBits at 64:1.
constexpr std::uintmax_t kMaxCompressionRatio = 4096;

// An image's pixels cannot outgrow what its file could hold: checked before the buffer is
// allocated and before the library reads, so a tiny file claiming 65535x65535 is refused at
// once rather than after gigabytes of allocation and a screen of library errors.
void check_claimed_size(const LoadContext& ctx, const std::string& file, const OIIO::ImageInput& input,
                        std::uintmax_t claimed) {
    const OIIO::ImageSpec& spec = input.spec();
    const std::uintmax_t size = regular_file_size(ctx, file);
    // Only a TIFF says when it is stored uncompressed; PNG is always deflated, and other formats
    // are held to the compression bound too.
    const std::string compression = spec.get_string_attribute("compression", "none");
    const bool packed = std::string(input.format_name()) != "tiff" || (!compression.empty() && compression != "none");
    const std::uintmax_t room = packed ? size * kMaxCompressionRatio : size;
    if (claimed > room) {
        std::ostringstream m;
        m << "truncated or corrupt image: " << spec.width << "x" << spec.height << " pixels need " << claimed
          << " bytes but the " << (packed ? "compressed " : "") << "file holds " << size << " bytes";
        ctx.fail_in(file, m.str());
    }
}

// Appends one 2D image (the current subimage of `input`) to `samples`, as raw samples of the
// file's own type (native order), kept at that width until finish() — OIIO's float conversion
// would normalise integers to [0,1] and lose the data's real values. Colour images are read by
// their first channel, which is the grey value of the greyscale-as-RGB slices scanners write.
void append_image(const LoadContext& ctx, OIIO::ImageInput& input, int subimage,
                  const std::string& file, StackLayout& layout, std::vector<unsigned char>& samples) {
    const OIIO::ImageSpec& spec = input.spec();
    if (spec.depth > 1) ctx.fail_in(file, "volume images (depth > 1) are not read as slices");
    ScalarType type{};
    TypeDesc read_as;
    if (!scalar_type_from_oiio(spec.format, type, read_as))
        ctx.fail_in(file, std::string("unsupported pixel type ") + spec.format.c_str());
    if (layout.first_file.empty()) {
        checked_voxel_count(ctx, spec.width, spec.height, 1, type);
        layout = {spec.width, spec.height, type, read_as, file, spec.nchannels};
    } else if (spec.width != layout.width || spec.height != layout.height || type != layout.type) {
        std::ostringstream m;
        m << "mixed image sizes or types: " << display_name(layout.first_file) << " is "
          << layout.width << "x" << layout.height << " " << scalar_type_name(layout.type) << ", "
          << display_name(file) << (subimage > 0 ? " page " + std::to_string(subimage + 1) : "")
          << " is " << spec.width << "x" << spec.height << " " << scalar_type_name(type);
        ctx.fail(m.str());
    }
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
    const std::size_t slice_bytes = pixels * read_as.size();
    check_claimed_size(ctx, file, input, pixels * spec.format.size() * std::size_t(std::max(spec.nchannels, 1)));
    const std::size_t slices_after = samples.size() / slice_bytes + 1;
    checked_voxel_count(ctx, layout.width, layout.height, std::int64_t(slices_after), layout.type);
    const std::size_t had = samples.size();
    samples.resize(had + slice_bytes);
    unsigned char* bytes = samples.data() + had;
    // A truncated slice may "succeed" with the missing rows zeroed; OpenImageIO still records
    // libtiff's or libpng's complaint, so any error text makes the slice unreadable.
    const bool read = input.read_image(subimage, 0, 0, 1, read_as, bytes);
    const std::string complaint = one_line_error(input.geterror());
    if (!read || !complaint.empty())
        ctx.fail_in(file, "cannot read image data: " + (complaint.empty() ? oiio_error(&input) : complaint));
}

// The stack at its own width (owned_voxels: u32, i32 and f64 become f32 with a note).
VolumePtr finish(const LoadContext& ctx, const StackLayout& layout, const std::vector<unsigned char>& samples) {
    const std::size_t pixels = std::size_t(layout.width) * std::size_t(layout.height);
    const std::size_t count = samples.size() / layout.read_as.size();
    const int depth = int(count / pixels);
    const ScalarType sample_type = layout.read_as == TypeDesc::FLOAT ? ScalarType::f32 : layout.type;
    if (layout.channels > 1)
        ctx.note("the images have " + std::to_string(layout.channels) +
                 " channels; the first was read (the grey value of greyscale images saved as colour)");
    // 2D image formats carry no reliable slice spacing (TIFF resolution is print DPI): unit spacing.
    return make_volume(ctx, layout.width, layout.height, depth, {1.0, 1.0, 1.0},
                       owned_voxels(ctx, samples.data(), count, sample_type, false, 0.95, 0.98), layout.type);
}

VolumePtr read_multipage(const LoadContext& ctx) {
    regular_file_size(ctx, ctx.path());
    auto input = OIIO::ImageInput::open(ctx.path());
    if (!input) ctx.fail("cannot open image: " + oiio_error(nullptr));
    StackLayout layout;
    std::vector<unsigned char> samples;
    int pages = 0;
    for (; input->seek_subimage(pages, 0); ++pages) {
        append_image(ctx, *input, pages, ctx.path(), layout, samples);
        ctx.progress(0.5);  // the page count is unknown until the end
    }
    // Seeking past the last page fails quietly; a page chain that breaks off (a truncated
    // file) fails with libtiff's "Failed to read directory at offset N", which OIIO passes on.
    // OIIO has no page count to compare against (no "oiio:subimages" for TIFF), so the text
    // is the only signal of a cut-off stack.
    const std::string seek_error = input->geterror();
    if (seek_error.find("directory") != std::string::npos)
        ctx.fail("truncated or corrupt image after page " + std::to_string(pages) + ": " + seek_error);
    if (samples.empty()) ctx.fail("image holds no readable pages");
    return finish(ctx, layout, samples);
}

// True for a file whose extension names an image format OpenImageIO reads: such a file in a
// slice folder is a slice and must load; anything else (notes, checksums) is passed over.
bool is_image_file(const std::string& path) {
    static const std::set<std::string> extensions = [] {
        std::set<std::string> all;
        // "tiff:tif,tiff;png:png;..." — every format OpenImageIO was built with.
        std::istringstream formats(OIIO::get_string_attribute("extension_list"));
        for (std::string format; std::getline(formats, format, ';');) {
            std::istringstream list(format.substr(format.find(':') + 1));
            for (std::string ext; std::getline(list, ext, ',');) all.insert(ext);
        }
        return all;
    }();
    std::string ext = std::filesystem::path(path).extension().string();
    if (ext.empty()) return false;
    ext.erase(0, 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return extensions.count(ext) > 0;
}

// The number a slice's name ends in before its extension ("ct_0012.png" -> 12), or -1.
long slice_number(const std::string& path) {
    const std::string stem = std::filesystem::path(path).stem().string();
    std::size_t i = stem.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(stem[i - 1]))) --i;
    if (i == stem.size() || stem.size() - i > 9) return -1;
    return std::stol(stem.substr(i));
}

// A numbered series must not skip a number: a missing slice would silently shift every slice
// after it and shorten the volume. Nor may two files claim one number ("a_1" and "a_01"): which
// of them is the slice cannot be known, and stacking both would lengthen the volume.
void check_no_missing_slice(const LoadContext& ctx, const std::vector<std::string>& slices) {
    for (std::size_t i = 1; i < slices.size(); ++i) {
        const long a = slice_number(slices[i - 1]), b = slice_number(slices[i]);
        if (a < 0 || b < 0) return;  // not a numbered series: natural order is all there is
        if (b == a)
            ctx.fail(display_name(slices[i - 1]) + " and " + display_name(slices[i]) + " both claim slice number " +
                     std::to_string(a) + ": remove one (two series in one folder, or a copy)");
        if (b != a + 1)
            ctx.fail("slice numbers jump from " + display_name(slices[i - 1]) + " to " + display_name(slices[i]) +
                     ": " + std::to_string(b - a - 1) + " slice(s) missing");
    }
}

VolumePtr read_folder(const LoadContext& ctx) {
    std::vector<std::string> slices;
    for (const auto& file : list_slice_files(ctx, ctx.path()))
        if (is_image_file(file)) slices.push_back(file);
    if (slices.empty()) ctx.fail("folder holds no readable images");
    check_no_missing_slice(ctx, slices);
    StackLayout layout;
    std::vector<unsigned char> samples;
    std::size_t done = 0;
    for (const auto& file : slices) {
        auto input = OIIO::ImageInput::open(file);
        if (!input) ctx.fail_in(file, "slice cannot be read: " + oiio_error(nullptr));
        append_image(ctx, *input, 0, file, layout, samples);
        ctx.progress(0.95 * double(++done) / double(slices.size()));
    }
    return finish(ctx, layout, samples);
}

}  // namespace

VolumePtr read_image_stack(const LoadContext& ctx) {
    // libpng and libjpeg print their own errors and warnings; OpenImageIO passes them on to us.
    const HeldStderr quiet;
    std::error_code ec;
    return std::filesystem::is_directory(ctx.path(), ec) ? read_folder(ctx) : read_multipage(ctx);
}

}  // namespace vs::io
