// zlib's one-shot compress2 and uncompress over byte vectors.
#include "zlib_bytes.h"

#include <stdexcept>

#include <zlib.h>

namespace vs::server {

std::vector<std::uint8_t> deflate_bytes(const std::vector<std::uint8_t>& raw) {
    uLongf size = compressBound(uLong(raw.size()));
    std::vector<std::uint8_t> packed(size);
    if (compress2(packed.data(), &size, raw.data(), uLong(raw.size()), 1) != Z_OK)
        throw std::runtime_error("zlib could not compress a payload");
    packed.resize(size);
    return packed;
}

std::vector<std::uint8_t> inflate_bytes(const std::vector<std::uint8_t>& packed, std::size_t raw_bytes,
                                        const std::string& what) {
    std::vector<std::uint8_t> raw(raw_bytes);
    uLongf size = uLongf(raw_bytes);
    if (uncompress(raw.data(), &size, packed.data(), uLong(packed.size())) != Z_OK || size != raw_bytes)
        throw std::runtime_error(what + "'s payload is not the zlib stream of its " + std::to_string(raw_bytes) +
                                 " bytes");
    return raw;
}

}  // namespace vs::server
