// NIfTI-1/-2 (.nii, .nii.gz, .hdr/.img) through nifticlib, with header sizes checked before it allocates.
#include <nifti2_io.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/io/file_bytes.h"
#include "core/io/file_geometry.h"
#include "core/io/format_readers.h"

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

// The grid's place in LPS: the sform when its code says it means something, else the qform
// (nifticlib has already built qto_xyz from the quaternion, pixdim and qfac), else none, with
// the unit spacing pixdim gives (core/README.md, Coordinates). NIfTI's world is RAS.
FileGeometry nifti_geometry(const LoadContext& ctx, const nifti_image& nim, glm::dvec3 spacing) {
    const nifti_dmat44* m = nim.sform_code > 0 ? &nim.sto_xyz : nim.qform_code > 0 ? &nim.qto_xyz : nullptr;
    if (!m) return {spacing, PhysicalSpace{}};
    glm::dmat3 axes;
    for (int a = 0; a < 3; ++a) axes[a] = lps_from_ras({m->m[0][a], m->m[1][a], m->m[2][a]});
    // Axes beyond dim[0] (a 2D image) have no meaningful column; the matrix still gives one.
    return geometry_from_axes(ctx, axes, lps_from_ras({m->m[0][3], m->m[1][3], m->m[2][3]}), true, spacing);
}

}  // namespace

VolumePtr read_nifti(const LoadContext& ctx) {
    std::lock_guard<std::mutex> lock(g_nifti_mutex);
    regular_file_size(ctx, ctx.path());
    nifti_set_debug_level(0);  // our error says what is wrong; no stderr chatter

    // Header only (read_data = 0): nifticlib allocates nvox * nbyper when loading data, so
    // sizes are checked against the data file first.
    NiftiImage image(nifti_image_read(ctx.path().c_str(), 0));
    if (!image) ctx.fail("not a readable NIfTI-1/NIfTI-2/ANALYZE header (bad magic, size or dimensions)");
    nifti_image& nim = *image;

    ScalarType type{};
    if (!scalar_type_from_nifti(nim.datatype, type))
        ctx.fail(std::string("unsupported NIfTI datatype \"") + nifti_datatype_string(nim.datatype) +
                 "\" (8/16/32-bit integers, float32, float64)");
    for (int d = 4; d <= 7 && d <= nim.dim[0]; ++d)
        if (nim.dim[d] > 1)
            ctx.fail("NIfTI has " + std::to_string(nim.dim[0]) +
                     " dimensions with more than one sample; only 3D scalar volumes are read");
    const std::int64_t nx = nim.dim[0] >= 1 ? nim.dim[1] : 1;
    const std::int64_t ny = nim.dim[0] >= 2 ? nim.dim[2] : 1;
    const std::int64_t nz = nim.dim[0] >= 3 ? nim.dim[3] : 1;
    const std::size_t voxels = checked_voxel_count(ctx, nx, ny, nz);
    const std::size_t bytes = byte_count(voxels, type);

    if (!nim.iname) ctx.fail("NIfTI header names no image data file");
    const std::string data_file = nim.iname;
    const std::uintmax_t size = regular_file_size(ctx, data_file);
    const std::uintmax_t offset = nim.iname_offset > 0 ? std::uintmax_t(nim.iname_offset) : 0;
    const bool compressed = nifti_is_gzfile(data_file.c_str());
    const std::uintmax_t capacity = compressed ? max_inflated_bytes(size) : size;
    if (capacity < offset || capacity - offset < bytes) {
        std::ostringstream m;
        m << "truncated data: the header describes " << bytes << " bytes from byte " << offset
          << " but the " << (compressed ? "compressed " : "") << "file holds " << size << " bytes";
        ctx.fail_in(data_file, m.str());
    }
    ctx.progress(0.05);

    // nifticlib reads, decompresses and byte-swaps to native order.
    if (nifti_image_load(&nim) != 0 || !nim.data)
        ctx.fail_in(data_file, "truncated or corrupt image data");
    ctx.progress(0.7);

    std::vector<float> values;
    convert_samples(ctx, nim.data, voxels, type, false, values, 0.7, 0.9);
    // scl_slope 0 means "no scaling" (the NIfTI-1 standard); otherwise value = slope * v + inter.
    if (std::isfinite(nim.scl_slope) && std::isfinite(nim.scl_inter) && nim.scl_slope != 0.0 &&
        (nim.scl_slope != 1.0 || nim.scl_inter != 0.0)) {
        for (float& v : values) {
            const double scaled = nim.scl_slope * double(v) + nim.scl_inter;
            // Scaling a finite voxel past float's range would turn it into Inf, which then
            // passes for a NaN/Inf voxel and zeroes the whole volume: refuse it instead.
            if (std::isfinite(v) && !(std::fabs(scaled) <= double(std::numeric_limits<float>::max()))) {
                std::ostringstream m;
                m << "scl_slope " << nim.scl_slope << " and scl_inter " << nim.scl_inter << " scale the value " << v
                  << " to " << scaled << ", beyond the float range the renderer works in";
                ctx.fail(m.str());
            }
            v = float(scaled);
        }
    }
    ctx.progress(0.95);
    const glm::dvec3 spacing{voxel_size(nim.pixdim[1]), voxel_size(nim.pixdim[2]),
                             voxel_size(nim.pixdim[3])};
    return make_volume(ctx, int(nx), int(ny), int(nz), nifti_geometry(ctx, nim, spacing), std::move(values), type);
}

}  // namespace vs::io
