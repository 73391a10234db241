// NRRD (.nrrd, .nhdr + detached data) through teem, with the header checked before teem allocates.
#include <teem/nrrd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/util/held_stderr.h"
#include "core/io/box_bytes.h"
#include "core/io/file_bytes.h"
#include "core/io/file_geometry.h"
#include "core/io/format_readers.h"
#include "core/io/mapped_voxels.h"
#include "core/io/nrrd_key_values.h"
#include "core/io/value_statements.h"

namespace vs::io {

namespace {

// teem's error stack (biff) is global state: one NRRD load at a time.
std::mutex g_teem_mutex;

// teem's error text is a stack of "[nrrd] function: problem" lines, innermost last; the
// innermost one says what is actually wrong.
std::string take_teem_error() {
    char* text = biffGetDone(NRRD);
    std::string all = text ? text : "";
    std::free(text);
    while (!all.empty() && (all.back() == '\n' || all.back() == ' ')) all.pop_back();
    const auto line_start = all.find_last_of('\n');
    std::string innermost = line_start == std::string::npos ? all : all.substr(line_start + 1);
    const auto colon = innermost.find(": ");
    if (innermost.rfind("[nrrd]", 0) == 0 && colon != std::string::npos)
        innermost = innermost.substr(colon + 2);
    return innermost.empty() ? "unreadable NRRD" : innermost;
}

struct TeemNrrd {
    Nrrd* nrrd = nrrdNew();
    NrrdIoState* io = nrrdIoStateNew();
    ~TeemNrrd() {
        nrrdNuke(nrrd);
        nrrdIoStateNix(io);
    }
};

bool scalar_type_from_teem(int teem_type, ScalarType& type) {
    switch (teem_type) {
        case nrrdTypeChar: type = ScalarType::i8; return true;
        case nrrdTypeUChar: type = ScalarType::u8; return true;
        case nrrdTypeShort: type = ScalarType::i16; return true;
        case nrrdTypeUShort: type = ScalarType::u16; return true;
        case nrrdTypeInt: type = ScalarType::i32; return true;
        case nrrdTypeUInt: type = ScalarType::u32; return true;
        case nrrdTypeFloat: type = ScalarType::f32; return true;
        case nrrdTypeDouble: type = ScalarType::f64; return true;
        default: return false;
    }
}

// A "data file: name%03d.raw min max step" pattern is a printf format from the file: allow
// only one %d-style conversion (flags and width), so it can never read arbitrary arguments.
bool is_safe_number_pattern(const std::string& format) {
    int conversions = 0;
    for (std::size_t n = 0; n < format.size(); ++n) {
        if (format[n] != '%') continue;
        std::size_t k = n + 1;
        while (k < format.size() && std::string_view("0123456789-+ ").find(format[k]) != std::string_view::npos) ++k;
        if (k >= format.size() || format[k] != 'd' || k - n > 8) return false;
        ++conversions;
        n = k;
    }
    return conversions == 1;
}

// teem opens the detached data files while it reads the header, and opening a FIFO (or a
// device) for reading can block for ever: the names the header gives are checked first to be
// regular files, relative ones against the header's folder as teem resolves them.
void check_detached_files(const LoadContext& ctx) {
    std::ifstream in(ctx.path(), std::ios::binary);
    const std::filesystem::path folder = std::filesystem::path(ctx.path()).parent_path();
    const auto check = [&](const std::string& name) {
        const std::filesystem::path p(name);
        if (name != "-") regular_file_size(ctx, (p.is_absolute() ? p : folder / p).string());
    };
    bool list = false;
    std::string line;
    for (int lines = 0; std::getline(in, line) && lines < 100000; ++lines) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (list) {
            if (!line.empty()) check(line);
            continue;
        }
        if (line.empty()) return;  // the header ends; attached data may follow
        const std::size_t colon = line.find(':');
        const std::string key = line.substr(0, colon);
        if (colon == std::string::npos || (key != "data file" && key != "datafile")) continue;
        std::istringstream value(line.substr(colon + 1));
        std::vector<std::string> words;
        for (std::string word; value >> word;) words.push_back(word);
        if (words.empty()) return;
        if (words[0] == "LIST") {
            list = true;
        } else if (words.size() >= 4 && is_safe_number_pattern(words[0])) {
            const long long min = std::atoll(words[1].c_str()), max = std::atoll(words[2].c_str()),
                            step = std::atoll(words[3].c_str());
            if (step == 0 || (max - min) / step < 0 || (max - min) / step >= Volume::kMaxVoxels) return;
            for (long long n = min; step > 0 ? n <= max : n >= max; n += step) {
                char name[4096];
                std::snprintf(name, sizeof name, words[0].c_str(), int(n));
                check(name);
            }
        } else {
            const std::size_t start = line.find_first_not_of(' ', colon + 1);
            check(start == std::string::npos ? "" : line.substr(start));
        }
    }
}

// The data files a header names (resolved against the header's folder), or the header file
// itself when the data is attached.
std::vector<std::string> data_files(const LoadContext& ctx, const NrrdIoState& io) {
    std::vector<std::string> files;
    const std::filesystem::path folder = io.path ? io.path : "";
    // A detached data file that is the header itself would have the header's text read as voxels.
    auto resolve = [&](const char* name) {
        const std::filesystem::path p(name);
        const std::string file = (p.is_absolute() ? p : folder / p).string();
        std::error_code ec;
        if (std::filesystem::equivalent(file, ctx.path(), ec))
            ctx.fail(std::string("data file \"") + name + "\" is this header itself, whose text would be read as voxels "
                     "(name the file that holds the data, or attach the data after the header's blank line)");
        return file;
    };
    if (io.dataFNFormat) {
        if (!is_safe_number_pattern(io.dataFNFormat))
            ctx.fail(std::string("detached data file pattern \"") + io.dataFNFormat +
                     "\" must hold exactly one %d");
        if (io.dataFNStep == 0) ctx.fail("detached data file pattern has step 0");
        const long long count =
            (static_cast<long long>(io.dataFNMax) - io.dataFNMin) / io.dataFNStep + 1;
        if (count <= 0 || count > Volume::kMaxVoxels) ctx.fail("detached data file pattern is empty");
        for (long long n = 0; n < count; ++n) {
            char name[4096];
            std::snprintf(name, sizeof name, io.dataFNFormat, int(io.dataFNMin + n * io.dataFNStep));
            files.push_back(resolve(name));
        }
    } else if (io.dataFNArr && io.dataFNArr->len > 0) {
        for (unsigned n = 0; n < io.dataFNArr->len; ++n) {
            if (std::string(io.dataFN[n]) == "-")
                ctx.fail("data file \"-\" (standard input) is not supported");
            files.push_back(resolve(io.dataFN[n]));
        }
    } else {
        files.push_back(ctx.path());
    }
    return files;
}

// Checks that the data the header describes can exist in the files that hold it, so that
// teem's up-front allocation of the full size can never exceed what the files could supply.
void check_data_fits(const LoadContext& ctx, const NrrdIoState& io, std::size_t expected_bytes) {
    std::uintmax_t available = 0;
    for (const auto& file : data_files(ctx, io)) available += regular_file_size(ctx, file);
    std::uintmax_t capacity = 0;
    std::string encoding = io.encoding ? io.encoding->name : "unknown";
    if (io.encoding == nrrdEncodingRaw) capacity = available;
    else if (io.encoding == nrrdEncodingGzip) capacity = max_inflated_bytes(available);
    else if (io.encoding == nrrdEncodingAscii) capacity = available * 8;  // >= 1 char per value
    else if (io.encoding == nrrdEncodingHex) capacity = available / 2;
    else ctx.fail("unsupported NRRD encoding \"" + encoding + "\" (raw, gzip, ascii, hex)");
    if (capacity < expected_bytes) {
        std::ostringstream m;
        m << "truncated data: the header describes " << expected_bytes << " bytes but the "
          << encoding << " data file(s) hold only " << available << " bytes";
        ctx.fail(m.str());
    }
}

// The axis of a 4-D NRRD that holds frames rather than space: the one axis outside the space
// directions, else the one range axis (kind vector, RGB-color, list ...: components per voxel),
// else the last (a time axis by convention). Sets `components` when it is a range axis.
unsigned frame_axis_of(const LoadContext& ctx, const Nrrd& h, bool& components) {
    unsigned spatial[NRRD_DIM_MAX], range[NRRD_DIM_MAX];
    const unsigned n_spatial = nrrdSpatialAxesGet(&h, spatial);
    const unsigned n_range = nrrdRangeAxesGet(&h, range);
    unsigned axis = h.dim - 1;
    if (n_spatial == 3) {
        axis = 0 + 1 + 2 + 3 - spatial[0] - spatial[1] - spatial[2];
    } else if (n_range == 1) {
        axis = range[0];
    } else if (n_range > 1) {
        ctx.fail("NRRD has " + std::to_string(n_range) + " non-spatial axes; one is allowed besides three spatial ones");
    }
    components = n_range > 0 && std::find(range, range + n_range, axis) != range + n_range;
    return axis;
}

// How a NRRD "space" maps to LPS (a sign per world axis), and whether it is patient space.
// teem's own header: scanner-xyz is LPS for a patient lying normally in the scanner; the
// generic 3D-right-handed space is taken as is; a left-handed one has z negated so that the
// world stays right-handed (what is drawn is then a rotation of the data, never a mirror).
bool lps_signs(const LoadContext& ctx, int space, glm::dvec3& sign) {
    switch (space) {
        case nrrdSpaceLeftPosteriorSuperior:
        case nrrdSpaceLeftPosteriorSuperiorTime: sign = {1, 1, 1}; return true;
        case nrrdSpaceRightAnteriorSuperior:
        case nrrdSpaceRightAnteriorSuperiorTime: sign = {-1, -1, 1}; return true;
        case nrrdSpaceLeftAnteriorSuperior:
        case nrrdSpaceLeftAnteriorSuperiorTime: sign = {1, -1, 1}; return true;
        case nrrdSpaceScannerXYZ:
        case nrrdSpaceScannerXYZTime: sign = {1, 1, 1}; return true;
        case nrrdSpace3DLeftHanded:
        case nrrdSpace3DLeftHandedTime: sign = {1, 1, -1}; return false;
        case nrrdSpaceRightUp:
        case nrrdSpaceRightDown:
            ctx.fail(std::string("NRRD space \"") + airEnumStr(nrrdSpace, space) + "\" is 2D; a volume needs a 3D space");
        default: sign = {1, 1, 1}; return false;  // 3D-right-handed, or only "space dimension: 3"
    }
}

// Origin and directions from "space origin" / "space directions", in LPS (core/README.md,
// Coordinates). Axes without a direction keep `spacing` and are completed perpendicular.
FileGeometry nrrd_geometry(const LoadContext& ctx, const Nrrd& n, glm::dvec3 spacing) {
    if (n.spaceDim != 3 && n.spaceDim != 4)
        ctx.fail("NRRD space dimension " + std::to_string(n.spaceDim) + ": only 3D spaces (or 3D + time) are read");
    glm::dvec3 sign;
    const bool anatomical = lps_signs(ctx, n.space, sign);
    glm::dmat3 axes(0.0);
    AxisSource source{"NRRD space directions", 0};
    // A mapped 4-D file has its frames on the last axis, which is not a grid axis.
    for (unsigned a = 0; a < n.dim && a < 3; ++a) {
        const double* d = n.axis[a].spaceDirection;
        if (!std::isfinite(d[0])) continue;  // "none": this axis has no direction
        axes[int(a)] = sign * glm::dvec3(d[0], d[1], d[2]);
        source.given |= 1u << a;  // a zero vector here is stated, and degenerate
    }
    glm::dvec3 origin(0.0);
    if (std::isfinite(n.spaceOrigin[0])) origin = sign * glm::dvec3(n.spaceOrigin[0], n.spaceOrigin[1], n.spaceOrigin[2]);
    return geometry_from_axes(ctx, axes, origin, anatomical, spacing, source);
}

// The three spatial axes' spacings, skipping axis `skip` (a 4-D file's frame axis), from
// "spacings" or the norm of each axis's "space directions" vector; 1 where neither is given.
glm::dvec3 axis_spacings(const Nrrd& n, unsigned skip) {
    glm::dvec3 spacing{1.0, 1.0, 1.0};
    for (unsigned a = 0, d = 0; a < n.dim && d < 3; ++a) {
        if (a == skip) continue;
        double value = 0.0;
        double direction[NRRD_SPACE_DIM_MAX];
        const int status = nrrdSpacingCalculate(&n, a, &value, direction);
        if ((status == nrrdSpacingStatusScalarNoSpace || status == nrrdSpacingStatusScalarWithSpace ||
             status == nrrdSpacingStatusDirection) && std::isfinite(value) && value != 0.0)
            spacing[int(d)] = std::fabs(value);
        ++d;
    }
    return spacing;
}

// Where the data starts in its (single) file, after the header and the line and byte skips,
// or -1 when teem cannot say: the header is read once more with the data file kept open, and
// its position is where teem would start reading. Closing that file is left to the caller.
long data_position(const std::string& path) {
    TeemNrrd probe;
    nrrdIoStateSet(probe.io, nrrdIoStateSkipData, AIR_TRUE);
    nrrdIoStateSet(probe.io, nrrdIoStateKeepNrrdDataFileOpen, AIR_TRUE);
    if (nrrdLoad(probe.nrrd, path.c_str(), probe.io) != 0) {
        take_teem_error();  // it read the first time, so this cannot happen; teem then reads the data
        return -1;
    }
    if (!probe.io->dataFile) return -1;
    const long position = std::ftell(probe.io->dataFile);
    std::fclose(probe.io->dataFile);
    probe.io->dataFile = nullptr;
    return position;
}

struct MappableData {
    std::string file;
    std::uintmax_t offset = 0;
};

// The file and byte offset of the voxels when they can be mapped rather than decoded by teem:
// raw encoding in a single file with a known start, and for a 4-D file only when the frames
// are the slowest axis (each frame is then one contiguous block). Whether the byte order, type
// and alignment allow a map is file_voxels' decision; it reads the same bytes otherwise.
std::optional<MappableData> mappable_data(const LoadContext& ctx, const NrrdIoState& io, const Nrrd& h,
                                          ScalarType type, std::size_t voxels, bool series, unsigned frame_axis) {
    if (io.encoding != nrrdEncodingRaw || io.dataFSkip) return std::nullopt;
    if (series && frame_axis != h.dim - 1) return std::nullopt;
    const auto files = data_files(ctx, io);
    if (files.size() != 1) return std::nullopt;
    const long data_start = data_position(ctx.path());
    if (data_start < 0) return std::nullopt;
    const std::uintmax_t frame_bytes = byte_count(voxels, type);
    MappableData data{files.front(), std::uintmax_t(data_start) + frame_bytes * std::uintmax_t(ctx.frame())};
    // "byte skip: -1": the data is the last bytes of the file (teem does not apply it early).
    if (io.byteSkip == -1) {
        const std::uintmax_t size = regular_file_size(ctx, data.file);
        const std::uintmax_t all_frames = frame_bytes * std::uintmax_t(ctx.frames());
        if (size < all_frames) return std::nullopt;  // check_data_fits has refused this already
        data.offset = size - all_frames + frame_bytes * std::uintmax_t(ctx.frame());
    }
    return data;
}

// Where a box of the voxels can be read from without teem: the single data file, the byte its
// data starts at and, for gzip, how many inflated bytes come before the frame read (the byte
// skip applies to the inflated data there, as teem applies it). Raw data where it could be mapped
// (mappable_data), and gzip under the same conditions with a byte skip of 0 or more; nothing
// for ascii and hex, several data files, per-file skips or a frame axis other than the slowest.
struct BoxData {
    std::string file;
    std::uintmax_t offset = 0;
    bool compressed = false;
    std::uintmax_t skip = 0;
};

std::optional<BoxData> box_data_of(const LoadContext& ctx, const NrrdIoState& io, const Nrrd& h, ScalarType type,
                                   std::size_t voxels, bool series, unsigned frame_axis) {
    if (io.encoding == nrrdEncodingRaw) {
        const auto mapped = mappable_data(ctx, io, h, type, voxels, series, frame_axis);
        if (!mapped) return std::nullopt;
        return BoxData{mapped->file, mapped->offset, false, 0};
    }
    if (io.encoding != nrrdEncodingGzip || io.dataFSkip || io.byteSkip < 0) return std::nullopt;
    if (series && frame_axis != h.dim - 1) return std::nullopt;
    const auto files = data_files(ctx, io);
    if (files.size() != 1) return std::nullopt;
    const long data_start = data_position(ctx.path());
    if (data_start < 0) return std::nullopt;
    return BoxData{files.front(), std::uintmax_t(data_start), true,
                   std::uintmax_t(io.byteSkip) + byte_count(voxels, type) * std::uintmax_t(ctx.frame())};
}

// The key/value pairs copied out of teem (which may hand out its own pointers or copies).
KeyValues key_values_of(const Nrrd& n) {
    KeyValues pairs;
    for (unsigned i = 0; i < nrrdKeyValueSize(&n); ++i) {
        char *key = nullptr, *value = nullptr;
        nrrdKeyValueIndex(&n, &key, &value, i);
        pairs.emplace_back(key ? key : "", value ? value : "");
        if (!nrrdStateKeyValueReturnInternalPointers) {
            std::free(key);
            std::free(value);
        }
    }
    return pairs;
}

// What the header states its values measure (core/io/value_statements.h): sample units and
// the key/value pairs.
ValueCalibration nrrd_calibration(const Nrrd& n) {
    return io::nrrd_calibration(n.sampleUnits ? n.sampleUnits : "", key_values_of(n));
}

// Pass 1 of every read: the header alone, after the checks that keep teem from blocking on a
// FIFO; teem still checks that detached data files can be opened. Called with g_teem_mutex held.
void load_header(const LoadContext& ctx, TeemNrrd& header) {
    regular_file_size(ctx, ctx.path());
    check_detached_files(ctx);
    nrrdIoStateSet(header.io, nrrdIoStateSkipData, AIR_TRUE);
    if (nrrdLoad(header.nrrd, ctx.path().c_str(), header.io) != 0)
        ctx.fail("cannot read NRRD header: " + take_teem_error());
    if (header.io->format != nrrdFormatNRRD) ctx.fail("not a NRRD file");
}

}  // namespace

VolumePtr read_nrrd(const LoadContext& ctx) {
    std::lock_guard<std::mutex> lock(g_teem_mutex);
    nrrdStateVerboseIO = 0;  // teem's warnings ("finished reading raw data, but file not at EOF")
    const HeldStderr quiet;  // and anything else it prints: its errors come through biff
    TeemNrrd header;
    load_header(ctx, header);
    const Nrrd& h = *header.nrrd;
    ScalarType type{};
    if (!scalar_type_from_teem(h.type, type))
        ctx.fail(std::string("unsupported NRRD type \"") +
                 airEnumStr(nrrdType, h.type) + "\" (8/16/32-bit integers, float, double)");
    if (h.dim < 1 || h.dim > 4)
        ctx.fail("NRRD has " + std::to_string(h.dim) + " axes; only 1-D to 3-D volumes and 4-D series are read");
    // A 4-D file holds frames (time) or components along one axis; one 3-D volume is read.
    bool components = false;
    const bool series = h.dim == 4;
    const unsigned frame_axis = series ? frame_axis_of(ctx, h, components) : 0;
    const auto clamped = [&](unsigned a) {
        return std::int64_t(std::min<std::size_t>(h.axis[a].size, std::size_t(Volume::kMaxVoxels) + 1));
    };
    std::int64_t dims[3] = {1, 1, 1}, frames = 1;
    for (unsigned a = 0, d = 0; a < h.dim; ++a) {
        if (series && a == frame_axis) frames = clamped(a);
        else dims[d++] = clamped(a);
    }
    // The whole is checked at f32, as before the type mattered here: teem holds the file's
    // samples while they are copied out at their own width.
    const std::size_t voxels = checked_grid_count(ctx, dims[0], dims[1], dims[2]);
    check_frame(ctx, frames, components ? "components per voxel" : "time frames");
    const glm::ivec3 grid{int(dims[0]), int(dims[1]), int(dims[2])};
    const std::uintmax_t frame_bytes = byte_count(voxels, type);
    const std::optional<BoxData> box_data =
        ctx.options().box_of ? box_data_of(ctx, *header.io, h, type, voxels, series, frame_axis) : std::nullopt;
    // The box is asked for only when this layout can be read by box; otherwise the whole is
    // read (and held, so checked against the memory) and load_volume copies the box out.
    const std::optional<GridBox> box = box_data ? ctx.read_box(grid, type) : std::nullopt;
    if (ctx.options().box_of && !box) checked_voxel_count(ctx, dims[0], dims[1], dims[2]);
    // A raw box needs only its own bytes in the file; compressed data must still be able to
    // hold everything up to the box's end (an upper bound, checked before allocating).
    const StoredBox stored{grid, scalar_type_size(type), box.value_or(GridBox{})};
    check_data_fits(ctx, *header.io,
                    box ? std::size_t(box_data->compressed ? box_data->skip + stored.end() : 0)
                        : std::size_t(frame_bytes * std::uintmax_t(frames)));
    ctx.progress(0.05);
    const ValueCalibration calibration = nrrd_calibration(h);
    // The geometry of the header pass, for data read without teem (a 4-D file's frames are then
    // its last axis, which the geometry leaves out).
    const auto header_geometry = [&] {
        const glm::dvec3 spacing = axis_spacings(h, series ? frame_axis : NRRD_DIM_MAX);
        return h.spaceDim > 0 ? nrrd_geometry(ctx, h, spacing) : FileGeometry{spacing, PhysicalSpace{}};
    };
    const bool big_endian = header.io->endian == airEndianBig;
    if (box) {
        const FileGeometry geometry = header_geometry();
        VoxelStorage voxels_of_box =
            box_data->compressed
                ? inflated_box_voxels(ctx, box_data->file, box_data->offset, box_data->skip, grid, *box, type,
                                      big_endian, 0.05, 0.95)
                : file_box_voxels(ctx, box_data->file, box_data->offset, grid, *box, type, big_endian, 0.05, 0.95);
        return make_volume(ctx, grid.x, grid.y, grid.z, geometry, std::move(voxels_of_box), type, {}, calibration);
    }
    if (const auto mapped = mappable_data(ctx, *header.io, h, type, voxels, series, frame_axis)) {
        const FileGeometry geometry = header_geometry();
        return make_volume(ctx, int(dims[0]), int(dims[1]), int(dims[2]), geometry,
                           file_voxels(ctx, mapped->file, mapped->offset, voxels, type, big_endian, 0.05, 0.95),
                           type, {}, calibration);
    }

    // Pass 2: the data. teem decodes, decompresses and byte-swaps to native order itself.
    TeemNrrd full;
    if (nrrdLoad(full.nrrd, ctx.path().c_str(), full.io) != 0)
        ctx.fail("cannot read NRRD data: " + take_teem_error());
    if (full.nrrd->type != h.type || nrrdElementNumber(full.nrrd) != voxels * std::size_t(frames) ||
        !full.nrrd->data)
        ctx.fail("NRRD changed between reading its header and its data");
    // teem's slice keeps the other axes' spacings and space directions.
    if (series) {
        TeemNrrd frame;
        if (nrrdSlice(frame.nrrd, full.nrrd, frame_axis, std::size_t(ctx.frame())) != 0)
            ctx.fail("cannot take frame " + std::to_string(ctx.frame()) + ": " + take_teem_error());
        std::swap(full.nrrd, frame.nrrd);
    }
    ctx.progress(0.7);

    const glm::dvec3 spacing = axis_spacings(*full.nrrd, NRRD_DIM_MAX);
    const FileGeometry geometry = full.nrrd->spaceDim > 0 ? nrrd_geometry(ctx, *full.nrrd, spacing)
                                                          : FileGeometry{spacing, PhysicalSpace{}};
    // teem has already swapped the data to native order.
    return make_volume(ctx, int(dims[0]), int(dims[1]), int(dims[2]), geometry,
                       owned_voxels(ctx, full.nrrd->data, voxels, type, false, 0.7, 0.95), type, {},
                       calibration);
}

KeyValues read_nrrd_key_values(const std::string& path) {
    const LoadOptions options;
    const LoadContext ctx(path, options);
    std::lock_guard<std::mutex> lock(g_teem_mutex);
    nrrdStateVerboseIO = 0;
    const HeldStderr quiet;
    TeemNrrd header;
    load_header(ctx, header);
    return key_values_of(*header.nrrd);
}

}  // namespace vs::io
