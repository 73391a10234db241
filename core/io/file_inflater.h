// A zlib or gzip stream inflated from a file through a buffer, for the readers of compressed data.
#pragma once

#include <zlib.h>

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/loader_support.h"

namespace vs::io {

// Reads `in` (positioned at the stream's first byte) through a buffer; ends the stream when it
// goes out of scope. 15 window bits + 32: both zlib and gzip headers (MetaImage writes zlib,
// .gz files gzip).
class FileInflater {
public:
    FileInflater(const LoadContext& ctx, const std::string& file, std::ifstream& in);
    ~FileInflater() { inflateEnd(&zs); }
    FileInflater(const FileInflater&) = delete;
    FileInflater& operator=(const FileInflater&) = delete;

    // Reads more input when the last is used up; the bytes read, 0 at the end of the file.
    std::size_t refill();
    // Inflates into [out, out + n); fails naming the file when the data is corrupt.
    int inflate_into(unsigned char* out, std::size_t n);

    // Exactly the next `n` inflated bytes into `out`, or (with `out` null) passed over; fails
    // naming the file, with `expected` (the bytes the header describes) in the message, when
    // the stream ends first. For readers that keep only part of what they inflate.
    void read_exactly(unsigned char* out, std::size_t n, std::uintmax_t expected);

    z_stream zs{};

private:
    const LoadContext& ctx_;
    const std::string& file_;
    std::ifstream& in_;
    std::vector<unsigned char> input_;
    std::uintmax_t produced_ = 0;  // inflated by read_exactly so far
};

}  // namespace vs::io
