// The MetaImage (.mha/.mhd) header: parsed by hand because Debian has no light MetaImage library
// (ITK's MetaIO comes only inside the whole toolkit), and the format is a short list of "Key = Value" lines.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/io/file_geometry.h"
#include "core/io/loader_support.h"

namespace vs::io {

struct MetaImageHeader {
    std::int64_t dims[3] = {1, 1, 1};
    ScalarType type = ScalarType::u8;
    glm::dvec3 spacing{1.0, 1.0, 1.0};
    // Offset / TransformMatrix / AnatomicalOrientation, in LPS (ITK's and MetaIO's world).
    PhysicalSpace space;
    bool big_endian = false;
    bool compressed = false;
    std::optional<std::uintmax_t> compressed_size;  // CompressedDataSize, when given
    // HeaderSize: bytes to skip in the data file; -1 means "the data is the file's last bytes".
    std::int64_t header_size = 0;
    std::string data_file;          // empty for ElementDataFile = LOCAL
    std::size_t local_data_offset;  // for LOCAL: where the data starts, just after the header
};

// Parses the header at the start of `text` (the file's first bytes). Fails through `ctx`,
// naming the key at fault, on anything missing, malformed or unsupported.
MetaImageHeader parse_metaimage_header(const LoadContext& ctx, std::string_view text);

}  // namespace vs::io
