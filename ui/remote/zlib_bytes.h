// Bytes deflated for the wire and inflated back, with zlib (the image and slice frames' payloads).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vs::server {

// Level 1: the link is local or a tunnel, and a render or slice is what the user waits for.
std::vector<std::uint8_t> deflate_bytes(const std::vector<std::uint8_t>& raw);
// Throws std::runtime_error naming `what` when `packed` is not the zlib stream of exactly
// `raw_bytes` bytes.
std::vector<std::uint8_t> inflate_bytes(const std::vector<std::uint8_t>& packed, std::size_t raw_bytes,
                                        const std::string& what);

}  // namespace vs::server
