// NIfTI-1/-2 (.nii, .nii.gz, .hdr/.img) through nifticlib, with header sizes checked before it allocates.
#include <nifti2_io.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/util/held_stderr.h"
#include "core/io/box_bytes.h"
#include "core/io/file_bytes.h"
#include "core/io/file_geometry.h"
#include "core/io/format_readers.h"
#include "core/io/mapped_voxels.h"
#include "core/io/value_statements.h"

namespace vs::io {

namespace {

// nifticlib keeps global options (debug level); serialise its use.
std::mutex g_nifti_mutex;

struct NiftiFree {
    void operator()(nifti_image* image) const { nifti_image_free(image); }
};
using NiftiImage = std::unique_ptr<nifti_image, NiftiFree>;

bool scalar_type_from_nifti(int datatype, ScalarType& type) {
    switch (datatype) {
        case DT_UINT8: type = ScalarType::u8; return true;
        case DT_INT8: type = ScalarType::i8; return true;
        case DT_UINT16: type = ScalarType::u16; return true;
        case DT_INT16: type = ScalarType::i16; return true;
        case DT_UINT32: type = ScalarType::u32; return true;
        case DT_INT32: type = ScalarType::i32; return true;
        case DT_FLOAT32: type = ScalarType::f32; return true;
        case DT_FLOAT64: type = ScalarType::f64; return true;
        default: return false;
    }
}

// NIfTI voxel sizes may be negative (a flipped axis) or 0 (unset); the grid step is |pixdim|,
// and an unset one means unit spacing.
double voxel_size(double pixdim) {
    return std::isfinite(pixdim) && pixdim != 0.0 ? std::fabs(pixdim) : 1.0;
}

// nifticlib replaces NaN and Inf floats by 0 as it reads (nifti_read_buffer) and says nothing;
// every other format keeps them, so the loader counts them and sets them to the minimum. So the
// float data's bytes are read once more through nifticlib's own znz reader (plain or gzip), and
// the voxels that were not finite become NaN again for the Volume to count.
void restore_non_finite(const LoadContext& ctx, const nifti_image& nim, const std::string& data_file,
                        std::uintmax_t start, ScalarType type, std::vector<float>& values) {
    if (type != ScalarType::f32 && type != ScalarType::f64) return;
    znzFile file = znzopen(data_file.c_str(), "rb", nifti_is_gzfile(data_file.c_str()));
    if (znz_isnull(file)) ctx.fail_in(data_file, "cannot be opened again to check for NaN/Inf voxels");
    const bool swap = nim.byteorder != nifti_short_order();
    const std::size_t size = scalar_type_size(type);
    std::vector<unsigned char> chunk(size * 65536);
    bool ok = znzseek(file, znz_off_t(start), SEEK_SET) >= 0;
    for (std::size_t done = 0; ok && done < values.size();) {
        const std::size_t n = std::min<std::size_t>(65536, values.size() - done);
        ok = znzread(chunk.data(), size, n, file) == n;
        for (std::size_t i = 0; ok && i < n; ++i) {
            unsigned char* bytes = chunk.data() + i * size;
            if (swap) std::reverse(bytes, bytes + size);
            double v = 0.0;
            if (type == ScalarType::f32) {
                float f;
                std::memcpy(&f, bytes, sizeof f);
                v = f;
            } else {
                std::memcpy(&v, bytes, sizeof v);
            }
            if (!std::isfinite(v)) values[done + i] = std::numeric_limits<float>::quiet_NaN();
        }
        done += n;
    }
    znzclose(file);
    if (!ok) ctx.fail_in(data_file, "truncated or corrupt image data");
}

// The grid's place in LPS: the sform when its code says it means something, else the qform
// (nifticlib has already built qto_xyz from the quaternion, pixdim and qfac), else none, with
// the unit spacing pixdim gives (core/README.md, Coordinates). NIfTI's world is RAS.
// What the header states its values measure (core/io/value_statements.h).
ValueCalibration nifti_calibration(const nifti_image& nim, bool scaled) {
    return io::nifti_calibration(std::string(nim.intent_name, strnlen(nim.intent_name, sizeof nim.intent_name)),
                                 nim.intent_code, scaled, nim.scl_slope, nim.scl_inter);
}

FileGeometry nifti_geometry(const LoadContext& ctx, const nifti_image& nim, glm::dvec3 spacing) {
    const nifti_dmat44* m = nim.sform_code > 0 ? &nim.sto_xyz : nim.qform_code > 0 ? &nim.qto_xyz : nullptr;
    if (!m) return {spacing, PhysicalSpace{}};
    glm::dmat3 axes;
    for (int a = 0; a < 3; ++a) axes[a] = lps_from_ras({m->m[0][a], m->m[1][a], m->m[2][a]});
    // Axes beyond dim[0] (a 2D image) have no meaningful column; the matrix still gives one.
    const AxisSource source{m == &nim.sto_xyz ? "NIfTI sform" : "NIfTI qform", (1u << unsigned(std::clamp<std::int64_t>(nim.ndim, 1, 3))) - 1u};
    return geometry_from_axes(ctx, axes, lps_from_ras({m->m[0][3], m->m[1][3], m->m[2][3]}), true, spacing, source);
}

// The volume of `count` samples of `type` at `data` (swapped when `swap`): integers at their
// own width when unscaled, everything else as float32, scaled by scl_slope and scl_inter when
// `scaled`. `nifticlib_start` is where in the data file the samples came from when nifticlib
// read them, so that the NaN and Inf it hid are restored (restore_non_finite); a box read from
// the file's own bytes (make_volume builds the box the context holds) keeps them as they are.
VolumePtr converted_volume(const LoadContext& ctx, const nifti_image& nim, glm::ivec3 grid, glm::dvec3 spacing,
                           const void* data, std::size_t count, ScalarType type, bool swap, bool scaled,
                           const std::string& data_file, std::optional<std::uintmax_t> nifticlib_start = {}) {
    const bool integer_storage = type == ScalarType::u8 || type == ScalarType::i8 || type == ScalarType::u16 ||
                                 type == ScalarType::i16;
    if (!scaled && integer_storage)  // at its own width; integers have no NaN for nifticlib to hide
        return make_volume(ctx, grid.x, grid.y, grid.z, nifti_geometry(ctx, nim, spacing),
                           owned_voxels(ctx, data, count, type, swap, 0.7, 0.95), type, {},
                           nifti_calibration(nim, scaled));
    std::vector<float> values;
    convert_samples(ctx, data, count, type, swap, values, 0.7, 0.9);
    if (nifticlib_start) restore_non_finite(ctx, nim, data_file, *nifticlib_start, type, values);
    if (scaled) rescale_values(ctx, data_file, values, nim.scl_slope, nim.scl_inter, "scl_slope", "scl_inter");
    ctx.progress(0.95);
    // Scaled data is float by nature; unscaled u32, i32 and f64 are held as float32 too.
    if (!scaled && (type == ScalarType::u32 || type == ScalarType::i32 || type == ScalarType::f64)) {
        const auto inexact = std::count_if(values.begin(), values.end(),
                                           [](float v) { return std::fabs(v) > float(1 << 24); });
        note_float32_storage(ctx, type, std::size_t(inexact));
    }
    return make_volume(ctx, grid.x, grid.y, grid.z, nifti_geometry(ctx, nim, spacing),
                       VoxelStorage::from_floats(std::move(values)), type, {}, nifti_calibration(nim, scaled));
}

}  // namespace

VolumePtr read_nifti(const LoadContext& ctx) {
    std::lock_guard<std::mutex> lock(g_nifti_mutex);
    regular_file_size(ctx, ctx.path());
    nifti_set_debug_level(0);  // our error says what is wrong; no stderr chatter
    const HeldStderr quiet;       // and what nifticlib prints whatever the level ("** ERROR: ...")

    // nifticlib's znz layer reads a gzip stream cut short, even by only its trailer, and says
    // nothing (a bad checksum reads as a bad header): the stream is checked whole first.
    // A box read inflates the stream itself, up to the box's end, and checks it that far only:
    // a rank of a data-parallel render must not inflate the whole file once more.
    const bool check_stream = !ctx.options().box_of;
    if (check_stream && nifti_is_gzfile(ctx.path().c_str())) check_compressed_stream_ends(ctx, ctx.path(), 0.0, 0.05);
    // Header only (read_data = 0): nifticlib allocates nvox * nbyper when loading data, so
    // sizes are checked against the data file first.
    NiftiImage image(nifti_image_read(ctx.path().c_str(), 0));
    if (!image) ctx.fail("not a readable NIfTI-1/NIfTI-2/ANALYZE header (bad magic, size or dimensions)");
    nifti_image& nim = *image;

    ScalarType type{};
    if (!scalar_type_from_nifti(nim.datatype, type))
        ctx.fail(std::string("unsupported NIfTI datatype \"") + nifti_datatype_string(nim.datatype) +
                 "\" (8/16/32-bit integers, float32, float64)");
    // A fourth axis is a time series (dim[4]) or components per voxel (dim[5], e.g. vectors);
    // one 3-D volume along it is read. More than one such axis is refused.
    int frame_axis = 0;
    for (int d = 4; d <= 7 && d <= nim.dim[0]; ++d) {
        if (nim.dim[d] <= 1) continue;
        if (frame_axis != 0 || d > 5)
            ctx.fail("NIfTI has more than one axis beyond the third with more than one sample (dim = " +
                     std::to_string(nim.dim[4]) + ", " + std::to_string(nim.dim[5]) + ", " +
                     std::to_string(nim.dim[6]) + ", " + std::to_string(nim.dim[7]) +
                     "); only 3-D volumes, time series and multi-component volumes are read");
        frame_axis = d;
    }
    const std::int64_t frames = frame_axis ? nim.dim[frame_axis] : 1;
    check_frame(ctx, frames, frame_axis == 5 ? "components per voxel" : "time frames");
    const std::int64_t nx = nim.dim[0] >= 1 ? nim.dim[1] : 1;
    const std::int64_t ny = nim.dim[0] >= 2 ? nim.dim[2] : 1;
    const std::int64_t nz = nim.dim[0] >= 3 ? nim.dim[3] : 1;
    const bool finite_scale = std::isfinite(nim.scl_slope) && std::isfinite(nim.scl_inter);
    const bool scaled = finite_scale && nim.scl_slope != 0.0 && (nim.scl_slope != 1.0 || nim.scl_inter != 0.0);
    // Scaled data is held as float32 whatever the file's type: the memory check counts that.
    const ScalarType held_as = scaled ? ScalarType::f32 : type;
    const std::size_t voxels = checked_grid_count(ctx, nx, ny, nz, held_as);
    const std::size_t bytes = byte_count(voxels, type);
    // Every frame must be in the file (the size check), though only one is read.
    const std::uintmax_t file_bytes = std::uintmax_t(bytes) * std::uintmax_t(frames);

    if (!nim.iname) ctx.fail("NIfTI header names no image data file");
    const std::string data_file = nim.iname;
    const std::uintmax_t size = regular_file_size(ctx, data_file);
    // A single file keeps its voxels after the header and the 4-byte extension flag (byte 352 in
    // NIfTI-1, 544 in NIfTI-2); nifticlib raises a smaller vox_offset only to the header's size,
    // so header bytes would be read as voxels. A separate image file starts anywhere but before 0.
    const bool one_file = nim.nifti_type == NIFTI_FTYPE_NIFTI1_1 || nim.nifti_type == NIFTI_FTYPE_NIFTI2_1;
    const std::int64_t first_voxel = !one_file ? 0 : nim.nifti_type == NIFTI_FTYPE_NIFTI2_1 ? 544 : 352;
    if (nim.iname_offset < first_voxel)
        ctx.fail("vox_offset lies " + std::string(one_file ? "inside the header: a single-file NIfTI keeps its voxels from byte " +
                                                                 std::to_string(first_voxel) + " on"
                                                           : "before the start of the image file"));
    const std::uintmax_t offset = std::uintmax_t(nim.iname_offset);
    const bool compressed = nifti_is_gzfile(data_file.c_str());
    // The frame is one contiguous block when the axes before its own (dim[4] for a component
    // axis) hold one sample each, as for every 3-D file and time series.
    const bool frame_contiguous = frame_axis == 0 || frame_axis == 4 || nim.dim[4] <= 1;
    const glm::ivec3 grid{int(nx), int(ny), int(nz)};
    // A box of a contiguous frame is read without nifticlib: its rows from the file, or its
    // slices from the inflated stream. Other layouts are read whole (and held, so checked
    // against the memory); load_volume copies the box out.
    const std::optional<GridBox> box = frame_contiguous ? ctx.read_box(grid, held_as) : std::nullopt;
    if (ctx.options().box_of && !box) checked_voxel_count(ctx, nx, ny, nz, held_as);
    // A box needs the file to hold only what comes up to the box's end (the bytes after it are
    // never read); a whole read needs every frame.
    const std::uintmax_t needed =
        box ? std::uintmax_t(bytes) * std::uintmax_t(ctx.frame()) + StoredBox{grid, scalar_type_size(type), *box}.end()
            : file_bytes;
    const std::uintmax_t capacity = compressed ? max_inflated_bytes(size) : size;
    if (capacity < offset || capacity - offset < needed) {
        std::ostringstream m;
        m << "truncated data: " << (box ? "the box needs " : "the header describes ") << needed << " bytes from byte "
          << offset
          << " but the " << (compressed ? "compressed " : "") << "file holds " << size << " bytes";
        ctx.fail_in(data_file, m.str());
    }
    if (check_stream && compressed && data_file != ctx.path()) check_compressed_stream_ends(ctx, data_file, 0.0, 0.05);
    ctx.progress(0.05);

    // scl_slope 0 means "no scaling" (the NIfTI-1 standard); otherwise value = slope * v + inter.
    // A slope or intercept that is not finite cannot scale anything: the data is read unscaled,
    // and the user is told, as when a slope of 0 comes with an intercept it then ignores.
    if (!finite_scale || (nim.scl_slope == 0.0 && nim.scl_inter != 0.0)) {
        std::ostringstream m;
        m << "scl_slope " << nim.scl_slope << " and scl_inter " << nim.scl_inter
          << (finite_scale ? " (a slope of 0 means no scaling)" : " are not finite")
          << ": the data is read unscaled";
        ctx.note(m.str());
    }
    const glm::dvec3 spacing{voxel_size(nim.pixdim[1]), voxel_size(nim.pixdim[2]),
                             voxel_size(nim.pixdim[3])};
    const std::uintmax_t start = offset + std::uintmax_t(bytes) * std::uintmax_t(ctx.frame());
    // nifti_short_order() is the host's order in nifticlib's terms.
    const bool swap = nim.byteorder != nifti_short_order();
    const bool big_endian = host_is_big_endian() != swap;
    if (box && !compressed && !scaled)
        return make_volume(ctx, grid.x, grid.y, grid.z, nifti_geometry(ctx, nim, spacing),
                           file_box_voxels(ctx, data_file, start, grid, *box, type, big_endian, 0.05, 0.95), type,
                           {}, nifti_calibration(nim, scaled));
    if (box) {
        const StoredBox stored{grid, scalar_type_size(type), *box};
        // The stream is the whole file (header included), so the frame starts `start` bytes in.
        const auto data = compressed ? inflate_box_bytes(ctx, data_file, 0, start, stored, 0.05, 0.7)
                                     : read_box_bytes(ctx, data_file, start, stored, 0.05, 0.7);
        const glm::ivec3 n = box->size();
        return converted_volume(ctx, nim, grid, spacing, data.data(),
                                std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z), type, swap, scaled,
                                data_file);
    }
    // Uncompressed and unscaled: the file's own bytes are the voxels, mapped where the byte
    // order and alignment allow (file_voxels), and NaN/Inf stay as they are in the file.
    if (!compressed && !scaled && frame_contiguous)
        return make_volume(ctx, int(nx), int(ny), int(nz), nifti_geometry(ctx, nim, spacing),
                           file_voxels(ctx, data_file, start, voxels, type, big_endian, 0.05, 0.95), type, {},
                           nifti_calibration(nim, scaled));

    // nifticlib reads, decompresses and byte-swaps to native order; for a 4-D file it reads the
    // one frame ("collapsing" the other axes: -1 keeps an axis whole, an index picks one slice).
    const void* data = nullptr;
    std::unique_ptr<void, decltype(&std::free)> frame_data(nullptr, &std::free);
    if (frame_axis == 0) {
        if (nifti_image_load(&nim) != 0 || !nim.data) ctx.fail_in(data_file, "truncated or corrupt image data");
        data = nim.data;
    } else {
        std::int64_t collapse[8] = {0, -1, -1, -1, -1, -1, -1, -1};
        collapse[frame_axis] = ctx.frame();
        void* frame = nullptr;
        const std::int64_t read = nifti_read_collapsed_image(&nim, collapse, &frame);
        frame_data.reset(frame);
        if (read != std::int64_t(bytes) || !frame) ctx.fail_in(data_file, "truncated or corrupt image data");
        data = frame;
    }
    ctx.progress(0.7);
    // nifticlib has swapped the samples to native order and hidden NaN and Inf as 0.
    return converted_volume(ctx, nim, grid, spacing, data, voxels, type, false, scaled, data_file, start);
}

}  // namespace vs::io
