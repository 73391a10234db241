// Headerless raw volumes: layout from the Open SciVis file name or from an explicit RawLayout.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <regex>
#include <sstream>

#include "core/io/format_readers.h"
#include "core/io/mapped_voxels.h"

namespace vs {

namespace {

[[noreturn]] void layout_error(const std::string& text, const std::string& problem) {
    throw VolumeLoadError("raw layout \"" + text + "\": " + problem +
                          " (expected NX,NY,NZ:type[:le|be[:SX,SY,SZ]])");
}

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, sep)) parts.push_back(part);
    if (!text.empty() && text.back() == sep) parts.emplace_back();
    return parts;
}

template <typename T>
bool parse_number(const std::string& s, T& value) {
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, value);
    return ec == std::errc() && ptr == end && !s.empty();
}

}  // namespace

RawLayout parse_raw_layout(const std::string& text) {
    const auto fields = split(text, ':');
    if (fields.size() < 2 || fields.size() > 4) layout_error(text, "wrong number of ':' fields");
    RawLayout layout;
    const auto dims = split(fields[0], ',');
    if (dims.size() != 3) layout_error(text, "dimensions need three comma-separated numbers");
    int* axes[3] = {&layout.nx, &layout.ny, &layout.nz};
    for (int a = 0; a < 3; ++a)
        if (!parse_number(dims[std::size_t(a)], *axes[a]) || *axes[a] <= 0)
            layout_error(text, "dimension \"" + dims[std::size_t(a)] + "\" is not a positive integer");
    if (!io::scalar_type_from_name(fields[1], layout.type))
        layout_error(text, "unknown type \"" + fields[1] +
                               "\" (uint8 int8 uint16 int16 uint32 int32 float32 float64)");
    if (fields.size() >= 3) {
        if (fields[2] == "be") layout.big_endian = true;
        else if (fields[2] != "le") layout_error(text, "byte order must be le or be, got \"" + fields[2] + "\"");
    }
    if (fields.size() == 4) {
        const auto sp = split(fields[3], ',');
        if (sp.size() != 3) layout_error(text, "spacing needs three comma-separated numbers");
        for (int a = 0; a < 3; ++a) {
            double v = 0;
            if (!parse_number(sp[std::size_t(a)], v) || !(v > 0) || !std::isfinite(v))
                layout_error(text, "spacing \"" + sp[std::size_t(a)] + "\" is not a positive number");
            layout.spacing[a] = v;
        }
    }
    return layout;
}

namespace io {

VolumePtr read_raw(const LoadContext& ctx, const RawLayout& layout) {
    const std::size_t voxels = checked_grid_count(ctx, layout.nx, layout.ny, layout.nz, layout.type);
    const glm::ivec3 dims{layout.nx, layout.ny, layout.nz};
    const std::optional<GridBox> box = ctx.read_box(dims, layout.type);
    const std::size_t bytes = byte_count(voxels, layout.type);
    const std::uintmax_t size = regular_file_size(ctx, ctx.path());
    // A box read needs only the box's rows (file_box_voxels checks they are there), so a file cut
    // short after them still gives its box; a file longer than the layout is wrong either way.
    const std::uintmax_t expected = layout.header_bytes + std::uintmax_t(bytes);
    if (box ? size > expected : size != expected) {
        std::ostringstream m;
        m << "header and data sizes disagree: " << layout.nx << "x" << layout.ny << "x"
          << layout.nz << " " << scalar_type_name(layout.type) << " needs "
          << layout.header_bytes + bytes << " bytes but the file holds " << size;
        ctx.fail(m.str());
    }
    VoxelStorage storage =
        box ? file_box_voxels(ctx, ctx.path(), layout.header_bytes, dims, *box, layout.type, layout.big_endian, 0.0,
                              0.95)
            : file_voxels(ctx, ctx.path(), layout.header_bytes, voxels, layout.type, layout.big_endian, 0.0, 0.95);
    return make_volume(ctx, layout.nx, layout.ny, layout.nz, layout.spacing, std::move(storage), layout.type);
}

VolumePtr read_raw_by_name(const LoadContext& ctx) {
    // Open SciVis convention: name_XxYxZ_type.raw, little endian, unit spacing.
    static const std::regex kPattern(R"(_(\d+)x(\d+)x(\d+)_([a-z0-9]+)\.raw$)",
                                     std::regex::icase);
    const std::string name = display_name(ctx.path());
    std::smatch m;
    if (!std::regex_search(name, m, kPattern))
        ctx.fail("raw file name does not give its layout: expected name_XxYxZ_type.raw "
                 "(e.g. engine_256x256x128_uint8.raw) or an explicit raw layout");
    std::int64_t dims[3];
    for (int a = 0; a < 3; ++a) {
        const std::string digits = m[a + 1].str();
        // More than 12 digits cannot be a valid size; this also keeps the parse from overflowing.
        if (digits.size() > 12 || !parse_number(digits, dims[a]))
            ctx.fail("dimension \"" + digits + "\" in the file name is too large");
    }
    RawLayout layout;
    std::string type_name = m[4].str();
    std::transform(type_name.begin(), type_name.end(), type_name.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (!scalar_type_from_name(type_name, layout.type))
        ctx.fail("unknown type \"" + type_name + "\" in the file name (uint8 int8 uint16 int16 "
                 "uint32 int32 float32 float64)");
    // Before narrowing to int: the dimensions are within the voxel limit once this passes.
    checked_grid_count(ctx, dims[0], dims[1], dims[2], layout.type);
    layout.nx = int(dims[0]);
    layout.ny = int(dims[1]);
    layout.nz = int(dims[2]);
    return read_raw(ctx, layout);
}

}  // namespace io
}  // namespace vs
