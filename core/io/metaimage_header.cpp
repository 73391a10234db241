// Hand parser for MetaImage headers (no light MetaIO library in Debian; see metaimage_header.h).
#include "core/io/metaimage_header.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <initializer_list>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace vs::io {

namespace {

std::string_view trim(std::string_view s) {
    const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t n = 0;
    while (n < s.size()) {
        while (n < s.size() && (s[n] == ' ' || s[n] == '\t')) ++n;
        const std::size_t start = n;
        while (n < s.size() && s[n] != ' ' && s[n] != '\t') ++n;
        if (n > start) out.push_back(s.substr(start, n - start));
    }
    return out;
}

class HeaderFields {
public:
    HeaderFields(const LoadContext& ctx, std::map<std::string, std::string> fields)
        : ctx_(ctx), fields_(std::move(fields)) {}

    const std::string* find(const std::string& key) const {
        const auto it = fields_.find(key);
        return it == fields_.end() ? nullptr : &it->second;
    }
    const std::string& require(const std::string& key) const {
        const std::string* value = find(key);
        if (!value) ctx_.fail("MetaImage header has no " + key);
        return *value;
    }
    bool boolean(const std::string& key, bool fallback) const {
        const std::string* value = find(key);
        if (!value) return fallback;
        std::string v = *value;
        std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (v == "true" || v == "1") return true;
        if (v == "false" || v == "0") return false;
        ctx_.fail("MetaImage " + key + " must be True or False, got \"" + *value + "\"");
    }
    template <typename T>
    std::vector<T> numbers(const std::string& key, std::size_t count) const {
        std::vector<T> out;
        for (auto word : words(require(key))) {
            T value{};
            const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
            if (ec != std::errc() || ptr != word.data() + word.size())
                ctx_.fail("MetaImage " + key + " holds \"" + std::string(word) + "\", not a number");
            out.push_back(value);
        }
        if (out.size() != count)
            ctx_.fail("MetaImage " + key + " needs " + std::to_string(count) + " values, got " +
                      std::to_string(out.size()));
        return out;
    }

private:
    const LoadContext& ctx_;
    std::map<std::string, std::string> fields_;
};

bool scalar_type_from_metaimage(const std::string& name, ScalarType& type) {
    static const std::map<std::string, ScalarType> kTypes = {
        {"MET_UCHAR", ScalarType::u8},   {"MET_CHAR", ScalarType::i8},
        {"MET_USHORT", ScalarType::u16}, {"MET_SHORT", ScalarType::i16},
        {"MET_UINT", ScalarType::u32},   {"MET_INT", ScalarType::i32},
        {"MET_FLOAT", ScalarType::f32},  {"MET_DOUBLE", ScalarType::f64}};
    const auto it = kTypes.find(name);
    if (it == kTypes.end()) return false;
    type = it->second;
    return true;
}

// The first of `keys` the header has, or nullptr (MetaIO accepts several names for one field).
const char* first_key(const HeaderFields& header, std::initializer_list<const char*> keys) {
    for (const char* key : keys)
        if (header.find(key)) return key;
    return nullptr;
}

// AnatomicalOrientation letters in ITK's (legacy SpatialOrientation) convention, which names
// where each axis comes FROM: "RAI" is the identity in LPS (i runs right to left, j anterior
// to posterior, k inferior to superior), as ITK writes it for an image with identity
// directions. Returns false for "???" (unknown) or a missing key.
bool directions_from_letters(const LoadContext& ctx, const std::string& code, int ndims, glm::dmat3& d) {
    if (code.find('?') != std::string::npos) return false;
    if (int(code.size()) != ndims) ctx.fail("MetaImage AnatomicalOrientation \"" + code + "\" needs " + std::to_string(ndims) + " letters");
    // "From" letters name the opposite end of each axis from the "to" letters directions_from_code reads.
    std::string to = code;
    for (char& c : to) {
        static constexpr std::string_view kFrom = "RLAPIS", kTo = "LRPASI";
        const auto n = kFrom.find(char(std::toupper(static_cast<unsigned char>(c))));
        c = n == std::string_view::npos ? '?' : kTo[n];
    }
    std::string problem;
    const auto directions = directions_from_code(to, &problem);
    if (!directions) {
        // The parser's reason is worded for the "to" letters; a repeated axis is said in the file's own.
        const bool repeated = problem.find("twice") != std::string::npos;
        ctx.fail("MetaImage AnatomicalOrientation \"" + code + "\" " +
                 (repeated ? problem.substr(problem.find("names the")) : "is not one of R/L, A/P, I/S per axis"));
    }
    for (int a = 0; a < ndims; ++a) d[a] = (*directions)[a];
    return true;
}

// Where the grid sits: Offset (or Position, Origin); the direction matrix TransformMatrix (or
// Rotation, Orientation), whose consecutive groups of NDims numbers are the directions of the
// axes i, j, k in turn, as ITK's MetaImageIO reads it; else the AnatomicalOrientation letters.
PhysicalSpace metaimage_space(const LoadContext& ctx, const HeaderFields& header, int ndims, glm::dvec3 spacing) {
    glm::dvec3 origin(0.0);
    if (const char* key = first_key(header, {"Offset", "Position", "Origin"})) {
        const auto v = header.numbers<double>(key, std::size_t(ndims));
        for (int a = 0; a < ndims; ++a) origin[a] = v[std::size_t(a)];
    }
    glm::dmat3 d(0.0);
    for (int a = 0; a < ndims; ++a) d[a][a] = 1.0;
    bool anatomical = false;
    AxisSource source{"MetaImage AnatomicalOrientation", (1u << ndims) - 1u};
    if (const char* key = first_key(header, {"TransformMatrix", "Rotation", "Orientation"})) {
        source.field = key;
        const auto v = header.numbers<double>(key, std::size_t(ndims * ndims));
        d = glm::dmat3(0.0);
        for (int a = 0; a < ndims; ++a)
            for (int r = 0; r < ndims; ++r) d[a][r] = v[std::size_t(a * ndims + r)];
        anatomical = true;
    } else if (const auto* letters = header.find("AnatomicalOrientation")) {
        anatomical = directions_from_letters(ctx, *letters, ndims, d);
    }
    glm::dmat3 axes(0.0);
    for (int a = 0; a < 3; ++a) axes[a] = d[a] * spacing[a];
    // Spacing stays ElementSpacing: the matrix holds unit directions, so its lengths are not steps.
    FileGeometry g = geometry_from_axes(ctx, axes, origin, anatomical, spacing, source);
    for (int a = 0; a < ndims; ++a)
        if (g.space.anatomical && std::abs(g.spacing[a] - spacing[a]) > 1e-3 * spacing[a])
            ctx.fail("MetaImage direction matrix column " + std::to_string(a) + " is not a unit vector");
    return g.space;
}

}  // namespace

MetaImageHeader parse_metaimage_header(const LoadContext& ctx, std::string_view text) {
    // Lines of "Key = Value" up to ElementDataFile, which the format requires to be last.
    std::map<std::string, std::string> fields;
    std::size_t pos = 0;
    std::size_t data_start = std::string_view::npos;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        const std::size_t next = end == std::string_view::npos ? text.size() : end + 1;
        const std::string_view line = trim(text.substr(pos, next - pos));
        pos = next;
        if (line.empty()) continue;
        // Binary bytes before ElementDataFile: the header ended without naming its data.
        if (std::any_of(line.begin(), line.end(),
                        [](char c) { return static_cast<unsigned char>(c) < 0x20 && c != '\t'; }))
            break;
        const std::size_t eq = line.find('=');
        if (eq == std::string_view::npos)
            ctx.fail("MetaImage header line \"" + std::string(line.substr(0, 60)) + "\" has no '='");
        const std::string key(trim(line.substr(0, eq)));
        // Two values for one key: which one the writer meant cannot be known, so neither is taken.
        if (!fields.emplace(key, std::string(trim(line.substr(eq + 1)))).second)
            ctx.fail("MetaImage header gives " + key + " twice; a key may appear once");
        if (key == "ElementDataFile") {
            data_start = pos;
            break;
        }
    }
    if (data_start == std::string_view::npos)
        ctx.fail("MetaImage header has no ElementDataFile line (it must end the text header, "
                 "within the first 64 KiB)");
    const HeaderFields header(ctx, std::move(fields));

    MetaImageHeader result;
    result.local_data_offset = data_start;
    if (const auto* object = header.find("ObjectType"); object && *object != "Image")
        ctx.fail("MetaImage ObjectType \"" + *object + "\" is not Image");
    const auto ndims = header.numbers<int>("NDims", 1)[0];
    if (ndims < 1 || ndims > 3)
        ctx.fail("MetaImage NDims " + std::to_string(ndims) + ": only 1D-3D volumes are read");
    const auto dims = header.numbers<std::int64_t>("DimSize", std::size_t(ndims));
    std::copy(dims.begin(), dims.end(), result.dims);

    const std::string& type_name = header.require("ElementType");
    if (!scalar_type_from_metaimage(type_name, result.type))
        ctx.fail("unsupported MetaImage ElementType \"" + type_name +
                 "\" (MET_UCHAR MET_CHAR MET_USHORT MET_SHORT MET_UINT MET_INT MET_FLOAT MET_DOUBLE)");
    // After the type: the memory check counts the voxels at their storage width.
    checked_grid_count(ctx, result.dims[0], result.dims[1], result.dims[2], result.type);
    if (const auto* channels = header.find("ElementNumberOfChannels"); channels && *channels != "1")
        ctx.fail("MetaImage has " + *channels + " channels per voxel; only scalar volumes are read");
    if (!header.boolean("BinaryData", true)) ctx.fail("ASCII MetaImage data is not supported");

    // ElementSpacing is the grid step; older writers give only ElementSize.
    const char* spacing_key = header.find("ElementSpacing") ? "ElementSpacing"
                              : header.find("ElementSize")  ? "ElementSize" : nullptr;
    if (spacing_key) {
        const auto spacing = header.numbers<double>(spacing_key, std::size_t(ndims));
        for (int a = 0; a < ndims; ++a) {
            if (!std::isfinite(spacing[std::size_t(a)]) || spacing[std::size_t(a)] <= 0)
                ctx.fail(std::string("MetaImage ") + spacing_key + " must be positive numbers");
            result.spacing[a] = spacing[std::size_t(a)];
        }
    }
    result.space = metaimage_space(ctx, header, ndims, result.spacing);
    result.big_endian = header.boolean("BinaryDataByteOrderMSB",
                                       header.boolean("ElementByteOrderMSB", false));
    result.compressed = header.boolean("CompressedData", false);
    if (header.find("CompressedDataSize")) {
        const auto size = header.numbers<std::int64_t>("CompressedDataSize", 1)[0];
        if (size <= 0) ctx.fail("MetaImage CompressedDataSize must be positive");
        result.compressed_size = std::uintmax_t(size);
    }
    if (header.find("HeaderSize")) {
        result.header_size = header.numbers<std::int64_t>("HeaderSize", 1)[0];
        if (result.header_size < -1) ctx.fail("MetaImage HeaderSize must be -1 or more");
        if (result.header_size == -1 && result.compressed)
            ctx.fail("MetaImage HeaderSize -1 cannot be used with compressed data");
    }

    const std::string& data_file = header.require("ElementDataFile");
    if (data_file == "LIST" || data_file.find('%') != std::string::npos ||
        words(data_file).size() > 1)
        ctx.fail("MetaImage ElementDataFile \"" + data_file +
                 "\": file lists and numbered slice patterns are not supported");
    if (data_file.empty()) ctx.fail("MetaImage ElementDataFile is empty");
    if (data_file != "LOCAL") result.data_file = data_file;
    return result;
}

}  // namespace vs::io
