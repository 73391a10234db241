// The format fixtures the loader tests write with each format's own library or layout: NRRD
// through teem, NIfTI through nifticlib, MetaImage by hand, image stacks through OpenImageIO.
#pragma once

#include <teem/nrrd.h>
#include <nifti2_io.h>
#include <OpenImageIO/typedesc.h>

#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "io_test_helpers.h"

namespace vs::test {

// A value offset that exercises the negative range of the signed types (-60), 0 for the others.
double offset_for(ScalarType type);

struct NrrdWrite {
    const NrrdEncoding* encoding = nrrdEncodingRaw;
    int endian = airEndianLittle;
    bool space_directions = false;  // else "spacings"
};
// Saves `grid` (+offset) as `type` through teem's nrrdSave; spacing (0.5, 1.5, 2.5).
void save_with_teem(const std::string& path, const Grid& grid, ScalarType type, double offset,
                    const NrrdWrite& how);

struct NiftiWrite {
    int file_type = NIFTI_FTYPE_NIFTI1_1;
    double slope = 0.0, intercept = 0.0;
    glm::dvec3 pixdim{0.8, 0.9, 2.5};
    std::vector<double> values;  // instead of the grid's, when not empty
};
// Writes `grid` (+offset) as `type` with nifti_image_write; `path` picks .nii/.nii.gz/.hdr.
void write_with_nifticlib(const std::string& path, const Grid& grid, ScalarType type, double offset,
                          const NiftiWrite& how);
// A float32 4-D NIfTI: `frames` copies of `grid`, frame t plus 100 t, along dim[axis] (4: time,
// 5: components).
void write_series_with_nifticlib(const std::string& path, const Grid& grid, int frames, int axis);

const char* met_type(ScalarType type);
std::string header_text(const Grid& grid, ScalarType type, bool big_endian, bool compressed,
                        const std::string& data_file, std::size_t compressed_size = 0);
// Writes `grid` as MetaImage: a single .mha, or a .mhd beside a .raw or .zraw data file.
std::string write_metaimage(const TempDir& dir, const std::string& stem, const Grid& grid,
                            ScalarType type, double offset, bool big_endian, bool compressed,
                            bool detached);

// `grid` (+offset_for(type)) written as MetaImage in every type, byte order, compression and
// layout (.mha, .mhd + data file), `visit` called with each file and its type.
void for_each_metaimage(const TempDir& dir, const Grid& grid,
                        const std::function<void(const std::string& path, ScalarType type)>& visit);

OIIO::TypeDesc oiio_type(ScalarType type);
// Slice k of `grid` (+offset) as samples of `type` in the host's byte order.
std::vector<unsigned char> slice_samples(const Grid& grid, int k, ScalarType type, double offset);
// All slices of `grid` as pages of one TIFF, written through OIIO's multi-subimage API.
void write_multipage_tiff(const std::string& path, const Grid& grid, ScalarType type, double offset);
void write_image(const std::string& path, int width, int height, ScalarType type,
                 const std::vector<unsigned char>& samples, int channels = 1);

}  // namespace vs::test
