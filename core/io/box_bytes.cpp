// Reading one box of a stored grid: positioned reads of its rows, or a stream inflated up to its end.
#include "core/io/box_bytes.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/io/file_bytes.h"
#include "core/io/file_inflater.h"

namespace vs::io {

namespace {

std::size_t row_bytes(const StoredBox& s) { return std::size_t(s.box.size().x) * s.element; }

// Byte of sample (i, j, k) from the grid's start.
std::uintmax_t sample_offset(const StoredBox& s, int i, int j, int k) {
    return ((std::uintmax_t(k) * std::uintmax_t(s.dims.y) + std::uintmax_t(j)) * std::uintmax_t(s.dims.x) +
            std::uintmax_t(i)) *
           s.element;
}

// A file descriptor closed when it goes out of scope.
struct ReadOnlyFile {
    int fd = -1;
    ~ReadOnlyFile() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::size_t StoredBox::bytes() const {
    const glm::ivec3 n = box.size();
    return std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z) * element;
}

std::uintmax_t StoredBox::end() const { return sample_offset(*this, box.hi.x - 1, box.hi.y - 1, box.hi.z - 1) + element; }

void read_box_into(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, const StoredBox& stored,
                   void* destination, double from, double to) {
    check_file_holds(ctx, file, offset, std::size_t(stored.end()));
    ReadOnlyFile in{::open(file.c_str(), O_RDONLY | O_CLOEXEC)};
    if (in.fd < 0) ctx.fail_in(file, std::string("cannot open file for reading (") + std::strerror(errno) + ")");
    const glm::ivec3 n = stored.box.size();
    // Rows that follow each other in the file are read at once: whole slices when the box spans
    // x, the whole box when it spans x and y.
    const bool whole_rows = n.x == stored.dims.x, whole_slices = whole_rows && n.y == stored.dims.y;
    const int rows_per_read = whole_slices ? n.y * n.z : whole_rows ? n.y : 1;
    const std::size_t run = row_bytes(stored) * std::size_t(rows_per_read);
    const int runs = n.y * n.z / rows_per_read;
    auto* out = static_cast<unsigned char*>(destination);
    for (int r = 0; r < runs; ++r) {
        const int first_row = r * rows_per_read;
        const int j = stored.box.lo.y + first_row % n.y, k = stored.box.lo.z + first_row / n.y;
        const std::uintmax_t at = offset + sample_offset(stored, stored.box.lo.x, j, k);
        unsigned char* to_bytes = out + std::size_t(first_row) * row_bytes(stored);
        for (std::size_t done = 0; done < run;) {
            const std::size_t piece = std::min<std::size_t>(run - done, std::size_t(1) << 26);
            const ssize_t got = ::pread(in.fd, to_bytes + done, piece, off_t(at + done));
            if (got < 0 && errno == EINTR) continue;
            if (got <= 0) ctx.fail_in(file, "read error (file changed while loading?)");
            done += std::size_t(got);
        }
        ctx.progress(from + (to - from) * double(r + 1) / double(runs));
    }
}

void inflate_box_into(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, std::uintmax_t skip,
                      const StoredBox& stored, void* destination, double from, double to) {
    check_inflatable(ctx, file, offset, skip + stored.end());
    std::ifstream in(file, std::ios::binary);
    if (!in) ctx.fail_in(file, "cannot open file for reading");
    in.seekg(std::streamoff(offset));
    if (!in) ctx.fail_in(file, "cannot seek to byte " + std::to_string(offset));
    FileInflater inflater(ctx, file, in);
    const std::uintmax_t expected = skip + stored.end();
    const glm::ivec3 n = stored.box.size();
    const GridBox& box = stored.box;
    const std::size_t grid_row = std::size_t(stored.dims.x) * stored.element;
    // One slice's rows of the box at a time, up to the end of its last row (a stream may end
    // right there): the parts of rows outside the box are inflated there too.
    std::vector<unsigned char> rows(grid_row * std::size_t(n.y - 1) + std::size_t(box.hi.x) * stored.element);
    auto* out = static_cast<unsigned char*>(destination);
    std::uintmax_t at = 0;  // inflated bytes of the grid passed so far
    inflater.read_exactly(nullptr, std::size_t(skip), expected);
    for (int k = 0; k < n.z; ++k) {
        const std::uintmax_t first = sample_offset(stored, 0, box.lo.y, box.lo.z + k);
        inflater.read_exactly(nullptr, std::size_t(first - at), expected);
        inflater.read_exactly(rows.data(), rows.size(), expected);
        at = first + rows.size();
        for (int j = 0; j < n.y; ++j)
            std::memcpy(out + (std::size_t(k) * std::size_t(n.y) + std::size_t(j)) * row_bytes(stored),
                        rows.data() + std::size_t(j) * grid_row + std::size_t(box.lo.x) * stored.element,
                        row_bytes(stored));
        ctx.progress(from + (to - from) * double(k + 1) / double(n.z));
    }
}

std::vector<unsigned char> read_box_bytes(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                                          const StoredBox& stored, double from, double to) {
    check_file_holds(ctx, file, offset, std::size_t(stored.end()));  // before allocating
    std::vector<unsigned char> bytes(stored.bytes());
    read_box_into(ctx, file, offset, stored, bytes.data(), from, to);
    return bytes;
}

std::vector<unsigned char> inflate_box_bytes(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                                             std::uintmax_t skip, const StoredBox& stored, double from, double to) {
    check_inflatable(ctx, file, offset, skip + stored.end());  // before allocating
    std::vector<unsigned char> bytes(stored.bytes());
    inflate_box_into(ctx, file, offset, skip, stored, bytes.data(), from, to);
    return bytes;
}

}  // namespace vs::io
