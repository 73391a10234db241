// The DICOM structure walk that stands between a damaged file and GDCM's assertions.
#include "core/io/dicom_structure.h"

#include "core/io/file_bytes.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <filesystem>

namespace vs::io {

namespace {

constexpr std::uint32_t kUndefined = 0xffffffffu;
// Sequences nest a few levels in real files; the limit keeps a hostile file from recursing deep.
constexpr int kMaxDepth = 32;

struct Encoding {
    bool explicit_vr = true;
    bool big_endian = false;
};

class Walker {
public:
    Walker(std::ifstream& in, std::uint64_t size) : in_(in), size_(size) {}

    const std::string& problem() const { return problem_; }
    bool has_pixel_data() const { return has_pixel_data_; }
    std::string transfer_syntax;

    // The file meta group from byte 132: explicit VR little endian whatever the data set uses.
    // Returns where the data set starts.
    std::uint64_t walk_meta() {
        std::uint64_t pos = 132;
        while (problem_.empty() && pos + 2 <= size_) {
            unsigned char group[2];
            if (!read_at(pos, group, 2) || (group[0] | group[1] << 8) != 0x0002) break;
            Header h;
            if (!read_header(pos, {true, false}, size_, h)) return pos;
            if (h.length == kUndefined) return fail(pos, h, "has an undefined length in the file meta group"), pos;
            if (h.element == 0x0010) {
                transfer_syntax.resize(std::min<std::uint32_t>(h.length, 64));
                read_at(h.value, transfer_syntax.data(), transfer_syntax.size());
                while (!transfer_syntax.empty() && (transfer_syntax.back() == '\0' || transfer_syntax.back() == ' '))
                    transfer_syntax.pop_back();
            }
            pos = h.value + h.length;
        }
        if (problem_.empty() && transfer_syntax.empty())
            problem_ = "damaged DICOM header: the file meta group has no TransferSyntaxUID (0002,0010)";
        return pos;
    }

    // Elements from `pos` to `end` (or, when `until_delimiter`, up to an item delimitation).
    void walk_dataset(std::uint64_t pos, std::uint64_t end, Encoding enc, int depth, bool until_delimiter) {
        if (depth > kMaxDepth) return fail_text("DICOM sequences nest more than 32 deep");
        while (problem_.empty() && pos < end) {
            Header h;
            if (!read_header(pos, enc, end, h)) return;
            if (h.group == 0xfffe) {
                if (until_delimiter && h.element == 0xe00d) {
                    delimiter_end_ = h.value;
                    return;
                }
                return fail(pos, h, "is an item tag outside a sequence");
            }
            if (depth == 0 && h.group == 0x7fe0 && h.element == 0x0010) has_pixel_data_ = true;
            if (h.length != kUndefined) {
                if (h.sequence && enc.explicit_vr) walk_items(h.value, h.value + h.length, enc, depth + 1, false, false);
                pos = h.value + h.length;
                continue;
            }
            const bool fragments = h.group == 0x7fe0 && h.element == 0x0010;
            const Encoding inner = h.vr_un ? Encoding{false, false} : enc;
            pos = walk_items(h.value, end, inner, depth + 1, true, fragments);
        }
        if (problem_.empty() && until_delimiter) fail_text("a DICOM item has no item delimitation before its end");
    }

private:
    struct Header {
        std::uint16_t group = 0, element = 0;
        std::uint32_t length = 0;
        std::uint64_t value = 0;  // where the value starts
        bool sequence = false, vr_un = false;
    };

    bool read_at(std::uint64_t pos, void* out, std::size_t n) {
        in_.clear();
        in_.seekg(std::streamoff(pos));
        return bool(in_.read(static_cast<char*>(out), std::streamsize(n)));
    }

    std::uint32_t number(const unsigned char* b, int n, bool big) const {
        std::uint32_t v = 0;
        for (int i = 0; i < n; ++i) v |= std::uint32_t(b[big ? n - 1 - i : i]) << (8 * i);
        return v;
    }

    bool read_header(std::uint64_t pos, Encoding enc, std::uint64_t end, Header& h) {
        unsigned char b[12];
        if (pos + 8 > end || !read_at(pos, b, 8)) return fail_at(pos, "an element header is cut off"), false;
        h.group = std::uint16_t(number(b, 2, enc.big_endian));
        h.element = std::uint16_t(number(b + 2, 2, enc.big_endian));
        std::uint64_t header = 8;
        if (h.group == 0xfffe || !enc.explicit_vr) {
            h.length = number(b + 4, 4, enc.big_endian);
        } else {
            const char vr[3] = {char(b[4]), char(b[5]), 0};
            if (vr[0] < 'A' || vr[0] > 'Z' || vr[1] < 'A' || vr[1] > 'Z')
                return fail(pos, h, "has no valid VR"), false;
            static const char* const kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
            bool long_form = false;
            for (const char* l : kLong) long_form |= std::strcmp(l, vr) == 0;
            if (long_form) {
                if (pos + 12 > end || !read_at(pos + 8, b + 8, 4)) return fail_at(pos, "an element header is cut off"), false;
                h.length = number(b + 8, 4, enc.big_endian);
                header = 12;
            } else {
                h.length = number(b + 6, 2, enc.big_endian);
            }
            h.sequence = std::strcmp(vr, "SQ") == 0;
            h.vr_un = std::strcmp(vr, "UN") == 0;
        }
        h.value = pos + header;
        if (h.length != kUndefined && h.value + h.length > end) {
            std::ostringstream m;
            m << "claims " << h.length << " bytes but " << (end == size_ ? "the file" : "its sequence")
              << " ends at byte " << end;
            // Cut-off pixel data is the usual damage (a copy that stopped early): said as such.
            if (h.group == 0x7fe0 && h.element == 0x0010 && end == size_)
                return problem_ = "truncated DICOM pixel data: element (7FE0,0010) at byte " + std::to_string(pos) + " " +
                                  m.str(), false;
            return fail(pos, h, m.str()), false;
        }
        return true;
    }

    // Items of a sequence (or fragments of encapsulated pixel data) from `pos`; with
    // `until_delimiter` they end at a sequence delimitation, else at `end`. Returns the byte after.
    std::uint64_t walk_items(std::uint64_t pos, std::uint64_t end, Encoding enc, int depth, bool until_delimiter,
                             bool fragments) {
        if (depth > kMaxDepth) return fail_text("DICOM sequences nest more than 32 deep"), end;
        while (problem_.empty() && pos < end) {
            Header h;
            if (!read_header(pos, {false, enc.big_endian}, end, h)) return end;
            if (h.group != 0xfffe) return fail(pos, h, "stands where a sequence item should"), end;
            if (h.element == 0xe0dd && until_delimiter) return h.value;
            if (h.element != 0xe000) return fail(pos, h, "is a delimiter out of place"), end;
            if (fragments) {
                if (h.length == kUndefined) return fail(pos, h, "is a pixel data fragment of undefined length"), end;
                pos = h.value + h.length;
            } else if (h.length == kUndefined) {
                walk_dataset(h.value, end, enc, depth, true);
                pos = delimiter_end_;
            } else {
                walk_dataset(h.value, h.value + h.length, enc, depth, false);
                pos = h.value + h.length;
            }
        }
        if (problem_.empty() && until_delimiter) fail_text("a DICOM sequence has no sequence delimitation before the end of the file");
        return end;
    }

    void fail(std::uint64_t pos, const Header& h, const std::string& what) {
        if (!problem_.empty()) return;
        char tag[16];
        std::snprintf(tag, sizeof tag, "(%04X,%04X)", h.group, h.element);
        problem_ = "damaged DICOM header: element " + std::string(tag) + " at byte " + std::to_string(pos) + " " + what;
    }
    void fail_at(std::uint64_t pos, const std::string& what) {
        if (problem_.empty()) problem_ = "damaged DICOM header: " + what + " at byte " + std::to_string(pos);
    }
    void fail_text(const std::string& what) {
        if (problem_.empty()) problem_ = "damaged DICOM header: " + what;
    }

    std::ifstream& in_;
    std::uint64_t size_;
    std::string problem_;
    bool has_pixel_data_ = false;
    std::uint64_t delimiter_end_ = 0;
};

}  // namespace

DicomStructure check_dicom_structure(const std::string& file) {
    DicomStructure out;
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(file, ec);
    std::ifstream in(file, std::ios::binary);
    char magic[132] = {};
    if (ec || !in || !in.read(magic, sizeof magic) || std::memcmp(magic + 128, "DICM", 4) != 0) {
        out.problem = "not a DICOM Part 10 file (no \"DICM\" after a 128-byte preamble)";
        return out;
    }
    out.part10 = true;
    Walker walker(in, size);
    const std::uint64_t data_set = walker.walk_meta();
    const std::string& ts = walker.transfer_syntax;
    // A deflated data set cannot be walked without inflating it; GDCM inflates it itself.
    if (walker.problem().empty() && ts != "1.2.840.10008.1.2.1.99") {
        const Encoding enc{ts != "1.2.840.10008.1.2", ts == "1.2.840.10008.1.2.2"};
        walker.walk_dataset(data_set, size, enc, 0, false);
    }
    out.problem = walker.problem();
    out.has_pixel_data = walker.has_pixel_data() || ts == "1.2.840.10008.1.2.1.99";
    return out;
}

void check_pixel_room(const LoadContext& ctx, const std::string& file, std::uintmax_t bytes, bool encapsulated,
                      bool deflated) {
    // JPEG-LS run mode and JPEG 2000 pack a uniform slice far tighter than deflate does; no real
    // slice is 65536 times smaller than its pixels.
    constexpr std::uintmax_t kMaxImageCompression = 65536;
    const std::uintmax_t size = regular_file_size(ctx, file);
    const std::uintmax_t room = encapsulated ? size * kMaxImageCompression : deflated ? max_inflated_bytes(size) : size;
    if (bytes > room) {
        std::ostringstream m;
        m << "DICOM pixel data claims " << bytes << " bytes of pixels but the "
          << (encapsulated ? "compressed " : deflated ? "deflated " : "") << "file holds " << size << " bytes";
        ctx.fail_in(file, m.str());
    }
}

}  // namespace vs::io
