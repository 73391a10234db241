// DICOM: one (multi-frame) file or a folder series, through GDCM.
//
// Why GDCM and not OpenImageIO's DICOM reader: OIIO reads one DICOM file as a rendered 2D image
// (via DCMTK's DicomImage) and exposes neither ImagePositionPatient / ImageOrientationPatient
// nor the raw stored values plus RescaleSlope/Intercept reliably, so it cannot order a series
// along the slice normal or recover Hounsfield units. GDCM gives the stored pixels, the
// rescale, origin, direction cosines and spacing per file, decodes the compressed transfer
// syntaxes (JPEG, JPEG-LS, JPEG 2000, RLE) and its writer lets the tests build real series.
#include <gdcmImageReader.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/io/dicom_plane.h"
#include "core/io/dicom_structure.h"
#include "core/io/file_bytes.h"
#include "core/io/file_geometry.h"
#include "core/io/folder_listing.h"
#include "core/io/isolated_parse.h"
#include "core/io/value_statements.h"
#include "core/io/format_readers.h"

namespace vs::io {

namespace {

// GDCM's diagnostics (gdcm::Trace) are global; loads take turns so each read's warnings are its own.
std::mutex g_gdcm_mutex;

// GDCM reports some damage only as a warning and still returns the image: a truncated file
// has its pixel data zero-padded with "Incomplete Pixel Data found". Warnings go to this
// stream (never to stderr) and are checked after each read.
std::ostringstream& gdcm_warnings() {
    static std::ostringstream stream;
    return stream;
}

void capture_gdcm_diagnostics() {
    gdcm::Trace::SetWarningStream(gdcm_warnings());
    gdcm::Trace::SetErrorStream(gdcm_warnings());
    gdcm::Trace::SetDebugStream(gdcm_warnings());
    gdcm::Trace::WarningOn();
    gdcm::Trace::ErrorOn();
    gdcm::Trace::DebugOff();
}

bool scalar_type_from_gdcm(gdcm::PixelFormat::ScalarType gdcm_type, ScalarType& type) {
    switch (gdcm_type) {
        case gdcm::PixelFormat::UINT8: type = ScalarType::u8; return true;
        case gdcm::PixelFormat::INT8: type = ScalarType::i8; return true;
        case gdcm::PixelFormat::UINT16: type = ScalarType::u16; return true;
        case gdcm::PixelFormat::INT16: type = ScalarType::i16; return true;
        case gdcm::PixelFormat::UINT32: type = ScalarType::u32; return true;
        case gdcm::PixelFormat::INT32: type = ScalarType::i32; return true;
        case gdcm::PixelFormat::FLOAT32: type = ScalarType::f32; return true;
        case gdcm::PixelFormat::FLOAT64: type = ScalarType::f64; return true;
        default: return false;
    }
}

// One decoded file: its frames' stored values already rescaled to float.
struct DicomSlice {
    std::string file;
    int columns = 0, rows = 0, frames = 0;
    ScalarType type = ScalarType::u8;
    glm::dvec3 position{0.0};  // ImagePositionPatient
    bool has_position = false;  // the file has ImagePositionPatient (GDCM reports 0,0,0 without)
    glm::dvec3 normal{0.0, 0.0, 1.0};  // row x column direction cosines
    glm::dvec3 row{1.0, 0.0, 0.0}, column{0.0, 1.0, 0.0};  // ImageOrientationPatient
    bool has_orientation = false;  // the file has ImageOrientationPatient (GDCM reports identity without)
    bool degenerate_orientation = false;  // its row and column are zero or parallel
    std::string modality;          // Modality (0008,0060): CT, MR, ...
    bool has_rescale = false;      // RescaleIntercept or RescaleSlope is in the file (or GDCM found a rescale)
    std::string rescale_type;      // RescaleType (0028,1054): HU, US (unspecified), ...
    double slope = 1.0, intercept = 0.0;
    glm::dvec3 spacing{1.0};   // PixelSpacing (x, y) and GDCM's slice spacing
    std::string series_uid;
    long instance_number = 0;
    bool monochrome1 = false;  // PhotometricInterpretation MONOCHROME1: the lowest value shows white
    std::vector<float> values;
    float min = 0.0f, max = 0.0f;  // of the values, kept when a box read lets the values go
};

// The plane and rescale tags as stored (core/io/dicom_plane.h) applied to `slice`; returns the stored
// ImagePositionPatient text when it is not three finite numbers (else "").
std::string read_slice_geometry_tags(const std::string& file, DicomSlice& slice) {
    const DicomPlaneTags tags = read_plane_tags(file);
    slice.modality = tags.modality;
    slice.has_rescale = slice.has_rescale || tags.has_rescale;
    slice.rescale_type = tags.rescale_type;
    slice.has_orientation = tags.has_orientation;
    slice.has_position = tags.has_position;
    if (tags.row) slice.row = *tags.row;
    if (tags.column) slice.column = *tags.column;
    if (tags.slice_gap) slice.spacing.z = *tags.slice_gap;
    return tags.bad_position;
}

// MONOCHROME1 (common in CR and DX radiographs) displays its lowest value white; every map and
// preset here reads high values as dense and bright, as MONOCHROME2 does. So the values are
// mirrored within their range, v -> min + max - v, which keeps the range and the histogram's
// shape, and the user is told.
// `sum` is min + max of the whole series (a box is mirrored within the whole's range, as its
// copy out of the whole would be).
void invert_monochrome1(const LoadContext& ctx, std::vector<float>& values, double sum) {
    for (float& v : values) v = float(sum - double(v));
    ctx.note("PhotometricInterpretation is MONOCHROME1 (lowest value shows white): values were "
             "inverted within their range so that bright means dense, as in MONOCHROME2");
}

// Decodes `file` with GDCM, which must already have survived it (read_slice).
bool decode_slice(const LoadContext& ctx, const std::string& file, DicomSlice& slice) {
    gdcm::ImageReader reader;
    reader.SetFileName(file.c_str());
    gdcm_warnings().str("");
    if (!reader.Read()) ctx.fail_in(file, "GDCM cannot read this DICOM image");
    if (gdcm_warnings().str().find("Incomplete Pixel Data") != std::string::npos)
        ctx.fail_in(file, "truncated DICOM pixel data");
    const gdcm::Image& image = reader.GetImage();
    const unsigned int* dims = image.GetDimensions();
    const gdcm::PixelFormat& format = image.GetPixelFormat();
    if (format.GetSamplesPerPixel() != 1)
        ctx.fail_in(file, "DICOM image has " + std::to_string(format.GetSamplesPerPixel()) +
                              " samples per pixel; only greyscale is read");
    if (!scalar_type_from_gdcm(format.GetScalarType(), slice.type))
        ctx.fail_in(file, std::string("unsupported DICOM pixel format ") + format.GetScalarTypeAsString());
    slice.file = file;
    slice.monochrome1 = image.GetPhotometricInterpretation() == gdcm::PhotometricInterpretation::MONOCHROME1;
    const std::int64_t frames = image.GetNumberOfDimensions() >= 3 ? dims[2] : 1;
    const std::size_t voxels = checked_voxel_count(ctx, dims[0], dims[1], frames);
    slice.columns = int(dims[0]);
    slice.rows = int(dims[1]);
    slice.frames = int(frames);
    const std::size_t bytes = byte_count(voxels, slice.type);
    const gdcm::TransferSyntax& syntax = image.GetTransferSyntax();
    check_pixel_room(ctx, file, bytes, syntax.IsEncapsulated(), syntax == gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian);
    if (image.GetBufferLength() != bytes)
        ctx.fail_in(file, "DICOM pixel data size disagrees with its rows, columns and bits allocated");
    std::vector<unsigned char> buffer(bytes);
    if (!image.GetBuffer(reinterpret_cast<char*>(buffer.data())))
        ctx.fail_in(file, "cannot decode DICOM pixel data (truncated or corrupt)");
    // GDCM hands back stored values in host byte order; the modality rescale makes them
    // physical (Hounsfield units for CT).
    convert_samples(ctx, buffer.data(), voxels, slice.type, false, slice.values, 0.0, 0.0);
    const double slope = image.GetSlope(), intercept = image.GetIntercept();
    slice.slope = slope;
    slice.intercept = intercept;
    // A rescale other than the identity comes from the file (an enhanced object keeps it in its
    // functional groups, where the header-only read does not look).
    slice.has_rescale = slice.has_rescale || slope != 1.0 || intercept != 0.0;
    if (slope != 1.0 || intercept != 0.0)
        rescale_values(ctx, file, slice.values, slope, intercept, "RescaleSlope", "RescaleIntercept");

    const double* origin = image.GetOrigin();
    const double* cosines = image.GetDirectionCosines();
    const double* spacing = image.GetSpacing();
    slice.position = {origin[0], origin[1], origin[2]};
    slice.row = {cosines[0], cosines[1], cosines[2]};
    slice.column = {cosines[3], cosines[4], cosines[5]};
    for (int a = 0; a < 3; ++a)
        slice.spacing[a] = std::isfinite(spacing[a]) && spacing[a] > 0 ? spacing[a] : 1.0;
    // The tags as stored: GDCM gives a default for a position it cannot parse and the identity
    // for a degenerate orientation.
    const std::string bad_position = read_slice_geometry_tags(file, slice);
    if (!bad_position.empty())
        ctx.fail_in(file, "ImagePositionPatient \"" + bad_position +
                              "\" is not three finite numbers, so the slice has no place in the series");
    const glm::dvec3 row = slice.row, col = slice.column;
    const glm::dvec3 normal{row.y * col.z - row.z * col.y, row.z * col.x - row.x * col.z,
                            row.x * col.y - row.y * col.x};
    const double length = std::sqrt(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z);
    // A zero or parallel row and column (degenerate ImageOrientationPatient) have no normal: the
    // slices still sort along z, and dicom_geometry places the grid unrotated with a note.
    slice.degenerate_orientation = !(length > 1e-6);
    if (!slice.degenerate_orientation) slice.normal = normal / length;
    slice.series_uid = dicom_tag_string(reader.GetFile(), gdcm::Tag(0x0020, 0x000e));
    slice.instance_number = std::strtol(dicom_tag_string(reader.GetFile(), gdcm::Tag(0x0020, 0x0013)).c_str(), nullptr, 10);
    return true;
}

// Decodes `file`; returns false if it is not a DICOM image at all (so folders may hold other
// files), fails through `ctx` if it is one we cannot use.
bool read_slice(const LoadContext& ctx, const std::string& file, DicomSlice& slice) {
    if (display_name(file) == "DICOMDIR") return false;  // the media's index, not a slice
    if (!std::ifstream(file, std::ios::binary))
        ctx.fail_in(file, std::string("cannot be read (") + std::strerror(errno) + ")");
    // GDCM only sees files whose structure holds together, and parses each first in a child
    // process: it asserts (aborting the process) on headers whose values are damaged, e.g. an
    // ImageOrientationPatient that is not six numbers, which no structure check can foresee.
    const DicomStructure structure = check_dicom_structure(file);
    if (!structure.part10) return false;
    if (!structure.problem.empty()) ctx.fail_in(file, structure.problem);
    if (!structure.has_pixel_data) ctx.fail_in(file, "this DICOM file has no PixelData (7FE0,0010)");
    const std::string problem = isolated_parse_problem([&] {
        DicomSlice scratch;
        decode_slice(LoadContext(ctx.path(), LoadOptions{}), file, scratch);
    });
    if (!problem.empty()) ctx.fail_in(file, "damaged DICOM header: GDCM's parse of it " + problem);
    return decode_slice(ctx, file, slice);
}

double dot(const glm::dvec3& a, const glm::dvec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(const glm::dvec3& a) { return std::sqrt(dot(a, a)); }

std::string triple(const glm::dvec3& v) {
    std::ostringstream m;
    m << v.x << "\\" << v.y << "\\" << v.z;
    return m.str();
}

// Slices stack into one grid only when they share its plane and pixel size: a localizer among
// axial slices, or a series with two PixelSpacings, would otherwise be drawn at the wrong place
// or size without a word.
void check_same_grid(const LoadContext& ctx, const DicomSlice& first, const DicomSlice& slice) {
    if (first.has_orientation && slice.has_orientation &&
        (length(first.row - slice.row) > 1e-4 || length(first.column - slice.column) > 1e-4))
        ctx.fail("DICOM slices differ in ImageOrientationPatient: " + display_name(first.file) + " has " +
                 triple(first.row) + "\\" + triple(first.column) + ", " + display_name(slice.file) + " has " +
                 triple(slice.row) + "\\" + triple(slice.column) + " (a localizer or a mixed series)");
    for (int a = 0; a < 2; ++a)
        if (std::fabs(first.spacing[a] - slice.spacing[a]) > 1e-4 * std::max(first.spacing[a], slice.spacing[a])) {
            std::ostringstream m;
            m << "DICOM slices differ in PixelSpacing: " << display_name(first.file) << " has " << first.spacing.y
              << "\\" << first.spacing.x << " mm, " << display_name(slice.file) << " has " << slice.spacing.y
              << "\\" << slice.spacing.x << " mm (slices of different pixel sizes are not resampled)";
            ctx.fail(m.str());
        }
}

// A series whose positions step sideways off the slice normal (a tilted gantry) is a sheared
// grid; stacking it orthogonally would misplace every slice but the first, so it is refused.
void check_no_tilt(const LoadContext& ctx, const DicomSlice& a, const DicomSlice& b) {
    const glm::dvec3 step = b.position - a.position;
    const double along = dot(step, a.normal);
    const double across = length(step - a.normal * along);
    if (across > std::max(1e-3, 0.01 * std::fabs(along))) {
        std::ostringstream m;
        m << "DICOM slice positions step " << std::atan2(across, std::fabs(along)) * 180.0 / 3.14159265358979
          << " degrees off the slice normal from " << display_name(a.file) << " to " << display_name(b.file)
          << " (a tilted gantry: sheared series are not resampled)";
        ctx.fail(m.str());
    }
}

// Slices positioned along the normal must be evenly spaced: an uneven gap is a missing slice or
// a mixed series, and stacking them at one spacing would distort the anatomy without a word.
void check_even_gaps(const LoadContext& ctx, const std::vector<DicomSlice>& slices,
                     const std::vector<double>& gaps, double spacing) {
    for (std::size_t n = 0; n < gaps.size(); ++n)
        if (std::fabs(gaps[n] - spacing) > std::max(1e-3, 0.01 * spacing)) {
            std::ostringstream m;
            m << "DICOM slices are not evenly spaced: " << display_name(slices[n].file) << " to "
              << display_name(slices[n + 1].file) << " is " << gaps[n] << " mm, the series' spacing "
              << spacing << " mm (a missing slice or a mixed series; uneven series are not resampled)";
            ctx.fail(m.str());
        }
}

// Orders slices along the slice normal by ImagePositionPatient, and returns the slice spacing:
// the median gap between neighbours, which every gap must then match.
double sort_along_normal(const LoadContext& ctx, std::vector<DicomSlice>& slices) {
    const glm::dvec3 normal = slices.front().normal;
    auto distance = [&](const DicomSlice& s) { return dot(s.position, normal); };
    for (const DicomSlice& s : slices)
        if (s.has_position != slices.front().has_position)
            ctx.fail_in((s.has_position ? slices.front() : s).file,
                        "this DICOM slice has no ImagePositionPatient while others of its series do");
    if (!slices.front().has_position) {
        // No usable ImagePositionPatient (e.g. secondary capture): fall back to InstanceNumber
        // and the slice spacing GDCM derived from SpacingBetweenSlices / SliceThickness.
        std::stable_sort(slices.begin(), slices.end(), [](const DicomSlice& a, const DicomSlice& b) {
            return a.instance_number < b.instance_number;
        });
        return slices.front().spacing.z;
    }
    std::stable_sort(slices.begin(), slices.end(), [&](const DicomSlice& a, const DicomSlice& b) {
        return distance(a) < distance(b);
    });
    std::vector<double> gaps;
    for (std::size_t n = 1; n < slices.size(); ++n) {
        const double gap = distance(slices[n]) - distance(slices[n - 1]);
        if (gap < 1e-4)
            ctx.fail("two DICOM slices lie at the same position (" + display_name(slices[n - 1].file) +
                     " and " + display_name(slices[n].file) + "): duplicate or mixed series");
        check_no_tilt(ctx, slices[n - 1], slices[n]);
        gaps.push_back(gap);
    }
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double spacing = sorted[sorted.size() / 2];
    check_even_gaps(ctx, slices, gaps, spacing);
    return spacing;
}

// The series' place in LPS (DICOM's own patient space): the first slice's ImagePositionPatient
// after sorting along the normal, and the row, column and normal directions; k runs along the
// normal toward increasing slice position, as the sort ordered it (core/README.md, Coordinates).
FileGeometry dicom_geometry(const LoadContext& ctx, const DicomSlice& first, glm::dvec3 spacing) {
    if (!first.has_orientation && !first.has_position) return {spacing, PhysicalSpace{}};
    const glm::dvec3 normal = first.has_orientation && first.degenerate_orientation ? glm::dvec3(0.0) : first.normal;
    const glm::dmat3 axes(first.row * spacing.x, first.column * spacing.y, normal * spacing.z);
    return geometry_from_axes(ctx, axes, first.has_position ? first.position : glm::dvec3(0.0),
                              first.has_orientation, spacing, {"ImageOrientationPatient"});
}

// The voxels of `box` of the sorted series: only the slices in its z range are decoded again
// (every slice was decoded once for its header and range), each cropped to the box's rows.
std::vector<float> box_of_series(const LoadContext& ctx, const std::vector<DicomSlice>& slices, const GridBox& box) {
    const glm::ivec3 n = box.size();
    std::vector<float> values;
    values.reserve(std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z));
    for (int k = box.lo.z; k < box.hi.z; ++k) {
        DicomSlice slice;
        decode_slice(ctx, slices[std::size_t(k)].file, slice);  // it survived GDCM's parse in the first pass
        for (int j = box.lo.y; j < box.hi.y; ++j) {
            const auto row = slice.values.begin() + std::ptrdiff_t(std::size_t(j) * std::size_t(slice.columns) + std::size_t(box.lo.x));
            values.insert(values.end(), row, row + n.x);
        }
        ctx.progress(0.9 + 0.05 * double(k - box.lo.z + 1) / double(n.z));
    }
    return values;
}

VolumePtr read_dicom_series(const LoadContext& ctx, const std::vector<std::string>& files,
                            bool is_folder) {
    // A box of a series of single-frame files keeps no slice's values in the first pass (a
    // multi-frame file is decoded whole by GDCM, so it is read whole and the box copied out).
    const bool keep_only_range = ctx.options().box_of && files.size() > 1;
    std::vector<DicomSlice> slices;
    std::size_t done = 0;
    for (const auto& file : files) {
        DicomSlice slice;
        if (read_slice(ctx, file, slice)) {
            if (!slices.empty()) {
                const DicomSlice& first = slices.front();
                if (slice.columns != first.columns || slice.rows != first.rows || slice.frames != 1 ||
                    first.frames != 1) {
                    ctx.fail("mixed DICOM slice sizes: " + display_name(first.file) + " is " +
                             std::to_string(first.columns) + "x" + std::to_string(first.rows) + "x" +
                             std::to_string(first.frames) + ", " + display_name(file) + " is " +
                             std::to_string(slice.columns) + "x" + std::to_string(slice.rows) + "x" +
                             std::to_string(slice.frames));
                }
                if (slice.series_uid != first.series_uid)
                    ctx.fail("folder holds more than one DICOM series (" + display_name(first.file) +
                             " and " + display_name(file) + " differ in SeriesInstanceUID)");
                // A slice missing its image plane module is refused by the position sort instead.
                if (slice.has_position == first.has_position) check_same_grid(ctx, first, slice);
                // Fail before the slices add up to more than a volume may hold (a box read
                // holds one slice at a time here, so only the grid's size is checked).
                checked_grid_count(ctx, first.columns, first.rows, std::int64_t(slices.size()) + 1);
            }
            if (keep_only_range && slice.frames == 1) {
                const auto [lo, hi] = std::minmax_element(slice.values.begin(), slice.values.end());
                slice.min = *lo;
                slice.max = *hi;
                std::vector<float>().swap(slice.values);
            }
            slices.push_back(std::move(slice));
        }
        ctx.progress(0.9 * double(++done) / double(files.size()));
    }
    if (slices.empty() && !is_folder)
        ctx.fail("not a readable DICOM image: " + check_dicom_structure(files.front()).problem);
    if (slices.empty()) ctx.fail("folder holds no readable DICOM images");

    const DicomSlice& first = slices.front();
    const int nx = first.columns, ny = first.rows;
    int nz = first.frames;
    double slice_spacing = first.spacing.z;
    if (slices.size() > 1) {
        slice_spacing = sort_along_normal(ctx, slices);
        nz = int(slices.size());
    }
    std::vector<float> values;
    if (keep_only_range && first.frames == 1) {
        const std::optional<GridBox> box = ctx.read_box({nx, ny, nz}, ScalarType::f32);
        values = box_of_series(ctx, slices, *box);
        if (first.monochrome1) {
            float lo = first.min, hi = first.max;
            for (const DicomSlice& slice : slices) {
                lo = std::min(lo, slice.min);
                hi = std::max(hi, slice.max);
            }
            invert_monochrome1(ctx, values, double(lo) + double(hi));
        }
    } else {
        const std::size_t slice_voxels = std::size_t(nx) * std::size_t(ny) * std::size_t(slices.front().frames);
        values.resize(checked_voxel_count(ctx, nx, ny, nz));
        for (std::size_t n = 0; n < slices.size(); ++n)
            std::copy(slices[n].values.begin(), slices[n].values.end(), values.begin() + std::ptrdiff_t(n * slice_voxels));
        if (first.monochrome1) {
            const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
            invert_monochrome1(ctx, values, double(*lo) + double(*hi));
        }
    }
    const glm::dvec3 spacing{slices.front().spacing.x, slices.front().spacing.y, slice_spacing};
    // Held as float32: the modality rescale (and MONOCHROME1's inversion) make the values physical
    // units that the stored integer type need not hold; the memory check counted 4 bytes.
    return make_volume(ctx, nx, ny, nz, dicom_geometry(ctx, slices.front(), spacing),
                       VoxelStorage::from_floats(std::move(values)), slices.front().type, slices.front().modality,
                       dicom_calibration({first.has_rescale, first.slope, first.intercept, first.rescale_type,
                                          first.modality}));
}

// A DICOM Part 10 file: 128-byte preamble, then "DICM". Read through file_head, which never
// blocks: the Open dialog asks this of every sub-folder it lists, "/proc" among them.
bool has_part10_magic(const std::filesystem::path& path) {
    const std::string head = file_head(path.string(), 132);
    return head.size() == 132 && head.compare(128, 4, "DICM") == 0;
}

}  // namespace

bool folder_has_dicom(const std::string& folder) {
    // A series is DICOM throughout, so a few files decide; probing every file of a large folder
    // of something else (listed by the Open dialog for each sub-folder) would cost a read each.
    constexpr int probes_at_most = 32;
    int probed = 0;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code type_ec;
        if (!it->is_regular_file(type_ec)) continue;
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext == ".dcm") return true;
        if (probed < probes_at_most && has_part10_magic(it->path())) return true;
        ++probed;
    }
    return false;
}

VolumePtr read_dicom(const LoadContext& ctx) {
    std::lock_guard<std::mutex> lock(g_gdcm_mutex);
    capture_gdcm_diagnostics();
    std::error_code ec;
    if (std::filesystem::is_directory(ctx.path(), ec))
        return read_dicom_series(ctx, list_slice_files(ctx, ctx.path()), true);
    regular_file_size(ctx, ctx.path());
    return read_dicom_series(ctx, {ctx.path()}, false);
}

}  // namespace vs::io
