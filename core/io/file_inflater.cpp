// FileInflater: zlib's inflate over a file read in buffered pieces.
#include "core/io/file_inflater.h"

#include <algorithm>
#include <sstream>

namespace vs::io {

FileInflater::FileInflater(const LoadContext& ctx, const std::string& file, std::ifstream& in)
    : ctx_(ctx), file_(file), in_(in), input_(1 << 16) {
    if (inflateInit2(&zs, 15 + 32) != Z_OK) ctx.fail_in(file, "cannot initialise zlib");
}

std::size_t FileInflater::refill() {
    if (zs.avail_in != 0) return zs.avail_in;
    in_.read(reinterpret_cast<char*>(input_.data()), std::streamsize(input_.size()));
    zs.next_in = input_.data();
    zs.avail_in = uInt(in_.gcount());
    return zs.avail_in;
}

int FileInflater::inflate_into(unsigned char* out, std::size_t n) {
    zs.next_out = out;
    zs.avail_out = uInt(n);
    const int status = inflate(&zs, Z_NO_FLUSH);
    if (status == Z_NEED_DICT || status == Z_DATA_ERROR || status == Z_MEM_ERROR || status == Z_STREAM_ERROR)
        ctx_.fail_in(file_, std::string("corrupt compressed data (zlib: ") + (zs.msg ? zs.msg : zError(status)) + ")");
    return status;
}

void FileInflater::read_exactly(unsigned char* out, std::size_t n, std::uintmax_t expected) {
    // Bytes passed over land in a scratch buffer: zlib has no way to skip output.
    std::vector<unsigned char> scratch(out ? 0 : std::min<std::size_t>(n, std::size_t(1) << 20));
    for (std::size_t done = 0; done < n;) {
        const std::size_t want = out ? std::min<std::size_t>(n - done, std::size_t(1) << 30)
                                     : std::min(n - done, scratch.size());
        // Inflated even when the file has no more input: zlib may still hold output.
        refill();
        const int status = inflate_into(out ? out + done : scratch.data(), want);
        const std::size_t got = want - zs.avail_out;
        done += got;
        produced_ += got;
        // Z_BUF_ERROR: no progress was possible, so the input is used up before the stream's end.
        if (done < n && (status == Z_STREAM_END || status == Z_BUF_ERROR)) {
            std::ostringstream m;
            m << "truncated compressed data: got " << produced_ << " of the " << expected
              << " bytes the header describes";
            ctx_.fail_in(file_, m.str());
        }
    }
}

}  // namespace vs::io
