// Plain and zlib/gzip file reading for every reader that does its own data I/O.
#include "core/io/file_bytes.h"

#include "core/io/file_inflater.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace vs::io {

std::string file_head(const std::string& path, std::size_t n) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) == 0 || ec) return {};
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) return {};
    std::string head(n, '\0');
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::read(fd, head.data() + got, n - got);
        if (r <= 0) break;
        got += std::size_t(r);
    }
    ::close(fd);
    head.resize(got);
    return head;
}

namespace {

constexpr std::size_t kIoChunk = std::size_t(1) << 22;  // 4 MiB between progress reports

std::ifstream open_at(const LoadContext& ctx, const std::string& file, std::uintmax_t offset) {
    std::ifstream in(file, std::ios::binary);
    if (!in) ctx.fail_in(file, "cannot open file for reading");
    in.seekg(std::streamoff(offset));
    if (!in) ctx.fail_in(file, "cannot seek to byte " + std::to_string(offset));
    return in;
}

}  // namespace

void check_file_holds(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, std::size_t length) {
    const std::uintmax_t size = regular_file_size(ctx, file);
    if (offset > size || size - offset < length) {
        std::ostringstream m;
        m << "truncated data: needs " << length << " bytes from byte " << offset
          << " but the file holds " << size << " bytes";
        ctx.fail_in(file, m.str());
    }
}

std::vector<unsigned char> read_file_bytes(const LoadContext& ctx, const std::string& file,
                                           std::uintmax_t offset, std::size_t length,
                                           double from, double to) {
    // Checked before allocating, so a header claiming a huge volume never causes a huge allocation.
    check_file_holds(ctx, file, offset, length);
    std::vector<unsigned char> bytes(length);
    read_file_into(ctx, file, offset, bytes.data(), length, from, to);
    return bytes;
}

void read_file_into(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, void* destination,
                    std::size_t length, double from, double to) {
    check_file_holds(ctx, file, offset, length);
    std::ifstream in = open_at(ctx, file, offset);
    auto* bytes = static_cast<char*>(destination);
    for (std::size_t done = 0; done < length;) {
        const std::size_t n = std::min(kIoChunk, length - done);
        in.read(bytes + done, std::streamsize(n));
        if (std::size_t(in.gcount()) != n) ctx.fail_in(file, "read error (file changed while loading?)");
        done += n;
        ctx.progress(from + (to - from) * double(done) / double(length));
    }
}

std::uintmax_t max_inflated_bytes(std::uintmax_t compressed) {
    constexpr std::uintmax_t kMaxDeflateRatio = 1032;
    return compressed * kMaxDeflateRatio + 1024;  // + room for tiny streams' fixed overhead
}

void check_inflatable(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, std::uintmax_t expected) {
    const std::uintmax_t size = regular_file_size(ctx, file);
    if (offset >= size) ctx.fail_in(file, "compressed data missing: the file ends at byte " +
                                              std::to_string(size));
    if (max_inflated_bytes(size - offset) < expected) {
        std::ostringstream m;
        m << "truncated data: " << (size - offset) << " compressed bytes cannot hold the "
          << expected << " bytes the header promises";
        ctx.fail_in(file, m.str());
    }
}

std::vector<unsigned char> inflate_file(const LoadContext& ctx, const std::string& file,
                                        std::uintmax_t offset, std::size_t expected,
                                        double from, double to) {
    check_inflatable(ctx, file, offset, expected);
    std::ifstream in = open_at(ctx, file, offset);
    FileInflater inflater(ctx, file, in);
    std::vector<unsigned char> out;
    out.reserve(std::min(expected, kIoChunk));
    unsigned char probe = 0;  // one byte past `expected` reveals a stream that is too long
    int status = Z_OK;
    while (status != Z_STREAM_END) {
        if (inflater.refill() == 0) break;  // input exhausted before the stream ended
        if (out.size() < expected) {
            const std::size_t grow = std::min(expected - out.size(), kIoChunk);
            const std::size_t had = out.size();
            out.resize(had + grow);
            status = inflater.inflate_into(out.data() + had, grow);
            out.resize(had + (grow - inflater.zs.avail_out));
            ctx.progress(from + (to - from) * double(out.size()) / double(std::max<std::size_t>(expected, 1)));
        } else {
            status = inflater.inflate_into(&probe, 1);
            if (inflater.zs.avail_out == 0) {
                std::ostringstream m;
                m << "header and data sizes disagree: the compressed data holds more than the "
                  << expected << " bytes the header describes";
                ctx.fail_in(file, m.str());
            }
        }
    }
    if (status != Z_STREAM_END || out.size() != expected) {
        std::ostringstream m;
        m << "truncated compressed data: got " << out.size() << " of the " << expected
          << " bytes the header describes";
        ctx.fail_in(file, m.str());
    }
    return out;
}

void check_compressed_stream_ends(const LoadContext& ctx, const std::string& file, double from, double to) {
    const std::uintmax_t size = regular_file_size(ctx, file);
    std::ifstream in = open_at(ctx, file, 0);
    FileInflater inflater(ctx, file, in);
    std::vector<unsigned char> scratch(kIoChunk);
    std::uintmax_t consumed = 0;
    int status = Z_OK;
    while (status != Z_STREAM_END) {
        if (inflater.zs.avail_in == 0) {
            const std::size_t got = inflater.refill();
            if (got == 0) break;
            consumed += got;
            ctx.progress(from + (to - from) * double(consumed) / double(std::max<std::uintmax_t>(size, 1)));
        }
        status = inflater.inflate_into(scratch.data(), scratch.size());
    }
    if (status != Z_STREAM_END)
        ctx.fail_in(file, "truncated compressed data: the stream ends without its end (for gzip, the 8-byte trailer "
                          "with the size and checksum), so the file was cut short");
}

}  // namespace vs::io
