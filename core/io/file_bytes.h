// Reading a file's bytes, plain or zlib/gzip-compressed, with sizes checked before allocating.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/loader_support.h"

namespace vs::io {

// Up to the first `n` bytes of `path`, for a sniffer deciding its format: never blocks and
// never fails. Empty for what is not a regular file or says it holds 0 bytes (the kernel's
// pseudo-files call themselves regular and empty, and a read of /proc/kmsg waits for the
// kernel); the read itself is non-blocking, and short where the file is.
std::string file_head(const std::string& path, std::size_t n);

// Fails naming the file ("truncated data: needs N bytes from byte O but the file holds S bytes")
// when it holds fewer than `length` bytes from `offset`.
void check_file_holds(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, std::size_t length);

// Exactly `length` bytes of `file` starting at `offset`; fails naming the file if it holds
// fewer (so a truncated file is an error, not a short read) — checked before allocating.
std::vector<unsigned char> read_file_bytes(const LoadContext& ctx, const std::string& file,
                                           std::uintmax_t offset, std::size_t length,
                                           double from = 0.0, double to = 1.0);
// The same into `destination`, which holds at least `length` bytes.
void read_file_into(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, void* destination,
                    std::size_t length, double from = 0.0, double to = 1.0);

// Fails naming the file when the compressed data from `offset` cannot inflate to `expected`
// bytes (max_inflated_bytes), or is missing: checked before allocating for them.
void check_inflatable(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, std::uintmax_t expected);

// Inflates the zlib or gzip stream (detected from its header) that starts at `offset` into
// exactly `expected` bytes. The output grows only as data actually decompresses, so a header
// claiming a huge volume over a tiny stream never causes a huge allocation. Fails naming the
// file on a corrupt stream, a stream that ends early, or one holding more than expected.
std::vector<unsigned char> inflate_file(const LoadContext& ctx, const std::string& file,
                                        std::uintmax_t offset, std::size_t expected,
                                        double from = 0.0, double to = 1.0);

// Inflates the whole zlib or gzip stream at the start of `file` without keeping its output, and
// fails naming the file unless it ends properly: a gzip file cut short, even by only its 8-byte
// trailer (CRC and size), or whose checksum disagrees. For readers whose library decompresses
// on its own and does not say (nifticlib's znz layer reads a stream without its trailer).
void check_compressed_stream_ends(const LoadContext& ctx, const std::string& file, double from = 0.0, double to = 1.0);

// Deflate cannot compress better than about 1032:1, so a compressed stream of `compressed`
// bytes can never hold more than this many; readers whose library allocates the full size
// up front (teem, nifticlib) check against it first.
std::uintmax_t max_inflated_bytes(std::uintmax_t compressed);

}  // namespace vs::io
