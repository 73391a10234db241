// MetaImage volumes (.mha with LOCAL data, .mhd + .raw/.zraw): hand-parsed header, zlib for compressed data.
#include <filesystem>
#include <optional>
#include <fstream>
#include <sstream>

#include "core/io/file_bytes.h"
#include "core/io/format_readers.h"
#include "core/io/mapped_voxels.h"
#include "core/io/metaimage_header.h"

namespace vs::io {

namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

std::string read_header_text(const LoadContext& ctx, std::uintmax_t file_size) {
    std::ifstream in(ctx.path(), std::ios::binary);
    if (!in) ctx.fail("cannot open file for reading");
    std::string text(std::size_t(std::min<std::uintmax_t>(file_size, kMaxHeaderBytes)), '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    return text;
}

}  // namespace

VolumePtr read_metaimage(const LoadContext& ctx) {
    const std::uintmax_t header_file_size = regular_file_size(ctx, ctx.path());
    const MetaImageHeader header =
        parse_metaimage_header(ctx, read_header_text(ctx, header_file_size));
    const std::size_t voxels = checked_grid_count(ctx, header.dims[0], header.dims[1], header.dims[2], header.type);
    const glm::ivec3 grid{int(header.dims[0]), int(header.dims[1]), int(header.dims[2])};
    // Every MetaImage layout read here is one block of samples, so a box is always read alone.
    const std::optional<GridBox> box = ctx.read_box(grid, header.type);
    const std::size_t bytes = byte_count(voxels, header.type);

    // The data: after the header in this file (LOCAL), or in a file beside the header.
    std::string data_file = ctx.path();
    std::uintmax_t offset = header.local_data_offset;
    if (!header.data_file.empty()) {
        const std::filesystem::path name(header.data_file);
        data_file = (name.is_absolute() ? name : std::filesystem::path(ctx.path()).parent_path() / name).string();
        offset = 0;
    }
    const std::uintmax_t data_file_size = regular_file_size(ctx, data_file);
    if (header.header_size > 0) offset = std::uintmax_t(header.header_size);
    if (header.header_size == -1) {
        if (data_file_size < bytes)
            ctx.fail_in(data_file, "truncated data: needs " + std::to_string(bytes) +
                                       " bytes but the file holds " + std::to_string(data_file_size));
        offset = data_file_size - bytes;
    }
    ctx.progress(0.02);

    const FileGeometry geometry{header.spacing, header.space};
    if (header.compressed) {
        if (header.compressed_size && offset <= data_file_size &&
            *header.compressed_size > data_file_size - offset) {
            ctx.fail_in(data_file, "truncated data: CompressedDataSize is " +
                                       std::to_string(*header.compressed_size) +
                                       " bytes but the file holds " +
                                       std::to_string(data_file_size - offset) + " after the header");
        }
        if (box)
            return make_volume(ctx, grid.x, grid.y, grid.z, geometry,
                               inflated_box_voxels(ctx, data_file, offset, 0, grid, *box, header.type,
                                                   header.big_endian, 0.02, 0.95),
                               header.type);
        const auto data = inflate_file(ctx, data_file, offset, bytes, 0.02, 0.7);
        return make_volume(ctx, int(header.dims[0]), int(header.dims[1]), int(header.dims[2]), geometry,
                           owned_voxels(ctx, data.data(), voxels, header.type,
                                        header.big_endian != host_is_big_endian(), 0.7, 0.95),
                           header.type);
    }
    // A box read needs only the bytes up to the box's end (file_box_voxels checks they are
    // there); more data than the header describes is wrong either way.
    if (offset > data_file_size || (box ? data_file_size - offset > bytes : data_file_size - offset != bytes)) {
        std::ostringstream m;
        m << "header and data sizes disagree: " << header.dims[0] << "x" << header.dims[1]
          << "x" << header.dims[2] << " " << scalar_type_name(header.type) << " needs "
          << bytes << " bytes of data but the file holds "
          << (offset > data_file_size ? 0 : data_file_size - offset);
        ctx.fail_in(data_file, m.str());
    }
    // Uncompressed: mapped where the layout allows (a MET_DOUBLE or foreign-endian file is read);
    // a box's rows are read.
    return make_volume(ctx, grid.x, grid.y, grid.z, geometry,
                       box ? file_box_voxels(ctx, data_file, offset, grid, *box, header.type, header.big_endian, 0.02,
                                             0.95)
                           : file_voxels(ctx, data_file, offset, voxels, header.type, header.big_endian, 0.02, 0.95),
                       header.type);
}

}  // namespace vs::io
