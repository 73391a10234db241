// The bytes of one box of a grid stored x fastest: read row by row from a plain file, or kept
// slice by slice from a compressed stream, so that only the box is ever held.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/loader_support.h"

namespace vs::io {

// A grid of `dims` samples of `element` bytes, x fastest, and the box of it to read.
struct StoredBox {
    glm::ivec3 dims{0};
    std::size_t element = 1;
    GridBox box;
    // The box's bytes (its voxels times the element size).
    std::size_t bytes() const;
    // Bytes from the grid's first sample to the end of the box's last row: what a file must hold.
    std::uintmax_t end() const;
};

// The rows of `stored.box` from the grid that starts at byte `offset` of `file`, packed into
// `destination` (stored.bytes() long); fails naming the file when it holds less than the box
// needs (the bytes after the box may be missing: they are never read).
void read_box_into(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, const StoredBox& stored,
                   void* destination, double from = 0.0, double to = 1.0);

// The same from the zlib or gzip stream that starts at byte `offset` of `file`, whose grid
// starts `skip` bytes into the inflated data: everything before the box is inflated and passed
// over, the box's slices are inflated one at a time (only the box's rows of each are kept), and
// inflation stops after the box's last row. Fails naming the file on a corrupt stream or one
// that ends before the box does.
void inflate_box_into(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, std::uintmax_t skip,
                      const StoredBox& stored, void* destination, double from = 0.0, double to = 1.0);

// The two above into a new buffer.
std::vector<unsigned char> read_box_bytes(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                                          const StoredBox& stored, double from = 0.0, double to = 1.0);
std::vector<unsigned char> inflate_box_bytes(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                                             std::uintmax_t skip, const StoredBox& stored, double from = 0.0,
                                             double to = 1.0);

}  // namespace vs::io
