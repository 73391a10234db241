// Image stacks through OpenImageIO: a multi-page TIFF, or a folder of numbered 2D images.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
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

// Checks one 2D image (the current subimage of `input`) against the stack's layout, which the
// first image sets: the same size and type throughout.
void check_image(const LoadContext& ctx, const OIIO::ImageInput& input, int subimage, const std::string& file,
                 StackLayout& layout) {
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
}

// Reads one 2D image (the current subimage of `input`, already checked) as raw samples of the
// file's own type (native order), kept at that width until finish() — OIIO's float conversion
// would normalise integers to [0,1] and lose the data's real values. Colour images are read by
// their first channel, which is the grey value of the greyscale-as-RGB slices scanners write.
// With a box, only the box's rows of the image are kept; otherwise the image is appended whole.
void append_image(const LoadContext& ctx, OIIO::ImageInput& input, int subimage, const std::string& file,
                  const StackLayout& layout, const std::optional<GridBox>& box, std::vector<unsigned char>& samples) {
    const OIIO::ImageSpec& spec = input.spec();
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
    const std::size_t sample = layout.read_as.size();
    const std::size_t slice_bytes = pixels * sample;
    check_claimed_size(ctx, file, input, pixels * spec.format.size() * std::size_t(std::max(spec.nchannels, 1)));
    std::vector<unsigned char> image(box ? slice_bytes : 0);
    const std::size_t had = samples.size();
    if (!box) samples.resize(had + slice_bytes);
    unsigned char* bytes = box ? image.data() : samples.data() + had;
    // A truncated slice may "succeed" with the missing rows zeroed; OpenImageIO still records
    // libtiff's or libpng's complaint, so any error text makes the slice unreadable.
    const bool read = input.read_image(subimage, 0, 0, 1, layout.read_as, bytes);
    const std::string complaint = one_line_error(input.geterror());
    if (!read || !complaint.empty())
        ctx.fail_in(file, "cannot read image data: " + (complaint.empty() ? oiio_error(&input) : complaint));
    if (!box) return;
    const std::size_t row = std::size_t(box->size().x) * sample;
    for (int j = box->lo.y; j < box->hi.y; ++j) {
        const unsigned char* from = image.data() + (std::size_t(j) * std::size_t(layout.width) + std::size_t(box->lo.x)) * sample;
        samples.insert(samples.end(), from, from + row);
    }
}

// The stack of `depth` images at its own width (owned_voxels: u32, i32 and f64 become f32 with a
// note); `samples` are the whole stack's, or the box's after LoadContext::read_box.
VolumePtr finish(const LoadContext& ctx, const StackLayout& layout, int depth, const std::vector<unsigned char>& samples) {
    const std::size_t count = samples.size() / layout.read_as.size();
    const ScalarType sample_type = layout.read_as == TypeDesc::FLOAT ? ScalarType::f32 : layout.type;
    if (layout.channels > 1)
        ctx.note("the images have " + std::to_string(layout.channels) +
                 " channels; the first was read (the grey value of greyscale images saved as colour)");
    // 2D image formats carry no reliable slice spacing (TIFF resolution is print DPI): unit spacing.
    return make_volume(ctx, layout.width, layout.height, depth, {1.0, 1.0, 1.0},
                       owned_voxels(ctx, samples.data(), count, sample_type, false, 0.95, 0.98), layout.type);
}

// The box of a stack of `depth` images of `layout` (LoadOptions::box_of), or nothing; the stack's
// grid is checked whole only when no box is read.
std::optional<GridBox> stack_box(const LoadContext& ctx, const StackLayout& layout, std::size_t depth) {
    checked_grid_count(ctx, layout.width, layout.height, std::int64_t(depth), layout.type);
    return ctx.read_box({layout.width, layout.height, int(depth)}, layout.type);
}

// Whether image k of the stack lies in the box (every image does without one).
bool in_box(const std::optional<GridBox>& box, std::size_t k) {
    return !box || (int(k) >= box->lo.z && int(k) < box->hi.z);
}

// Samples of the whole stack, or of the box, reserved up front when the box is known.
std::vector<unsigned char> stack_samples(const StackLayout& layout, const std::optional<GridBox>& box) {
    std::vector<unsigned char> samples;
    if (box) {
        const glm::ivec3 n = box->size();
        samples.reserve(std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z) * layout.read_as.size());
    }
    return samples;
}

VolumePtr read_multipage(const LoadContext& ctx) {
    regular_file_size(ctx, ctx.path());
    auto input = OIIO::ImageInput::open(ctx.path());
    if (!input) ctx.fail("cannot open image: " + oiio_error(nullptr));
    // The pages' headers first (OIIO has no page count): the box needs the stack's depth.
    StackLayout layout;
    int pages = 0;
    for (; input->seek_subimage(pages, 0); ++pages) {
        check_image(ctx, *input, pages, ctx.path(), layout);
        ctx.progress(0.1);
    }
    // Seeking past the last page fails quietly; a page chain that breaks off (a truncated
    // file) fails with libtiff's "Failed to read directory at offset N", which OIIO passes on.
    // OIIO has no page count to compare against (no "oiio:subimages" for TIFF), so the text
    // is the only signal of a cut-off stack.
    const std::string seek_error = input->geterror();
    if (seek_error.find("directory") != std::string::npos)
        ctx.fail("truncated or corrupt image after page " + std::to_string(pages) + ": " + seek_error);
    if (pages == 0) ctx.fail("image holds no readable pages");
    const std::optional<GridBox> box = stack_box(ctx, layout, std::size_t(pages));
    std::vector<unsigned char> samples = stack_samples(layout, box);
    for (int page = 0; page < pages; ++page) {
        if (!in_box(box, std::size_t(page))) continue;
        if (!input->seek_subimage(page, 0)) ctx.fail("page " + std::to_string(page + 1) + " cannot be read again: " + oiio_error(input.get()));
        append_image(ctx, *input, page, ctx.path(), layout, box, samples);
        ctx.progress(0.1 + 0.85 * double(page + 1) / double(pages));
    }
    return finish(ctx, layout, pages, samples);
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
    // The first image sets the layout, and with it the box; only the box's images are read
    // after it (the others are not opened, so their own problems go unseen).
    StackLayout layout;
    std::optional<GridBox> box;
    std::vector<unsigned char> samples;
    for (std::size_t k = 0; k < slices.size(); ++k) {
        if (k > 0 && !in_box(box, k)) continue;
        const std::string& file = slices[k];
        auto input = OIIO::ImageInput::open(file);
        if (!input) ctx.fail_in(file, "slice cannot be read: " + oiio_error(nullptr));
        check_image(ctx, *input, 0, file, layout);
        if (k == 0) {
            box = stack_box(ctx, layout, slices.size());
            samples = stack_samples(layout, box);
            if (!in_box(box, 0)) continue;
        }
        append_image(ctx, *input, 0, file, layout, box, samples);
        ctx.progress(0.95 * double(k + 1) / double(slices.size()));
    }
    return finish(ctx, layout, int(slices.size()), samples);
}

}  // namespace

VolumePtr read_image_stack(const LoadContext& ctx) {
    // libpng and libjpeg print their own errors and warnings; OpenImageIO passes them on to us.
    const HeldStderr quiet;
    std::error_code ec;
    return std::filesystem::is_directory(ctx.path(), ec) ? read_folder(ctx) : read_multipage(ctx);
}

}  // namespace vs::io
