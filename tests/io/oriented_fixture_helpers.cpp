// Writes one world object on differently oriented grids through teem, nifticlib, GDCM and a MetaImage header.
#include "oriented_fixture_helpers.h"

#include <gtest/gtest.h>
#include <nifti2_io.h>
#include <teem/nrrd.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "dicom_slice_writer.h"
#include "io_test_helpers.h"

namespace vs::test {

const std::vector<Storage>& storages() {
    static const std::vector<Storage> kStorages = {
        {"identity", {0, 1, 2}, {1, 1, 1}},
        {"flipped", {0, 1, 2}, {-1, 1, -1}},
        {"axis-cycled", {1, 2, 0}, {-1, 1, -1}},
        {"mirrored", {0, 1, 2}, {-1, 1, 1}},
    };
    return kStorages;
}

double world_object(glm::dvec3 p) {
    auto blob = [&](glm::dvec3 c, double r, double v) {
        const glm::dvec3 d = (p - c) / r;
        return v * std::exp(-(d.x * d.x + d.y * d.y + d.z * d.z));
    };
    return blob({6, 7, 5}, 4.0, 900) + blob({13, 5, 10}, 2.5, 1500) + blob({9, 14, 9}, 2.0, 1200) +
           blob({15, 15, 3}, 1.5, 2000);
}

StoredGrid store_object(const Storage& st, glm::ivec3 world_dims, glm::dvec3 world_spacing) {
    StoredGrid g;
    glm::dvec3 origin(0.0);
    for (int a = 0; a < 3; ++a) {
        const int w = st.axis[a];
        g.dims[a] = world_dims[w];
        g.spacing[a] = world_spacing[w];
        g.space.directions[a] = glm::dvec3(0.0);
        g.space.directions[a][w] = double(st.sign[a]);
        // A reversed axis starts at the far side of the world box.
        if (st.sign[a] < 0) origin[w] = (world_dims[w] - 1) * world_spacing[w];
    }
    g.space.origin = origin;
    g.space.anatomical = true;
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i)
                g.values.push_back(float(world_object(g.space.world_from_grid(glm::dvec3(i, j, k) * g.spacing))));
    return g;
}

namespace {

// The LPS step of one voxel along grid axis a.
glm::dvec3 axis_step(const StoredGrid& g, int a) { return g.space.directions[a] * g.spacing[a]; }

// The grid's values as native-order samples of `type`.
std::vector<unsigned char> native_samples(const StoredGrid& g, ScalarType type) {
    return encode_samples(std::vector<double>(g.values.begin(), g.values.end()), type,
                          std::endian::native == std::endian::big);
}

}  // namespace

void write_nrrd_oriented(const std::string& path, const StoredGrid& g, const std::string& space_name, ScalarType type,
                         const std::vector<std::pair<std::string, std::string>>& key_values) {
    const bool ras = space_name == "RAS";
    const glm::dvec3 sign = ras ? glm::dvec3(-1, -1, 1) : glm::dvec3(1);
    Nrrd* nrrd = nrrdNew();
    std::vector<unsigned char> data = native_samples(g, type);
    const std::size_t sizes[3] = {std::size_t(g.dims.x), std::size_t(g.dims.y), std::size_t(g.dims.z)};
    ASSERT_EQ(nrrdWrap_nva(nrrd, data.data(), teem_type(type), 3, sizes), 0);
    for (const auto& [key, value] : key_values) ASSERT_EQ(nrrdKeyValueAdd(nrrd, key.c_str(), value.c_str()), 0);
    ASSERT_EQ(nrrdSpaceSet(nrrd, ras ? nrrdSpaceRightAnteriorSuperior : nrrdSpaceLeftPosteriorSuperior), 0);
    double dirs[3][NRRD_SPACE_DIM_MAX] = {};
    for (int a = 0; a < 3; ++a)
        for (int r = 0; r < 3; ++r) dirs[a][r] = sign[r] * axis_step(g, a)[r];
    nrrdAxisInfoSet_va(nrrd, nrrdAxisInfoSpaceDirection, dirs[0], dirs[1], dirs[2]);
    const double origin[3] = {sign.x * g.space.origin.x, sign.y * g.space.origin.y, sign.z * g.space.origin.z};
    ASSERT_EQ(nrrdSpaceOriginSet(nrrd, origin), 0);
    const int status = nrrdSave(path.c_str(), nrrd, nullptr);
    nrrdNix(nrrd);  // the samples are ours
    ASSERT_EQ(status, 0) << "teem could not write " << path;
}

void write_nifti_oriented(const std::string& path, const StoredGrid& g, bool use_qform, ScalarType type) {
    const int64_t dims[8] = {3, g.dims.x, g.dims.y, g.dims.z, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, nifti_datatype(type), 1);
    ASSERT_NE(nim, nullptr);
    ASSERT_EQ(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
    const std::vector<unsigned char> samples = native_samples(g, type);
    std::memcpy(nim->data, samples.data(), samples.size());
    // RAS: negate the LPS x and y rows.
    nifti_dmat44 m{};
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 step = axis_step(g, a);
        m.m[0][a] = -step.x;
        m.m[1][a] = -step.y;
        m.m[2][a] = step.z;
    }
    m.m[0][3] = -g.space.origin.x;
    m.m[1][3] = -g.space.origin.y;
    m.m[2][3] = g.space.origin.z;
    m.m[3][3] = 1.0;
    nim->dx = nim->pixdim[1] = g.spacing.x;
    nim->dy = nim->pixdim[2] = g.spacing.y;
    nim->dz = nim->pixdim[3] = g.spacing.z;
    if (use_qform) {
        nim->qform_code = NIFTI_XFORM_SCANNER_ANAT;
        nim->sform_code = 0;
        double dx, dy, dz;
        nifti_dmat44_to_quatern(m, &nim->quatern_b, &nim->quatern_c, &nim->quatern_d, &nim->qoffset_x,
                                &nim->qoffset_y, &nim->qoffset_z, &dx, &dy, &dz, &nim->qfac);
        nim->pixdim[0] = nim->qfac;
    } else {
        nim->qform_code = 0;
        nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
        nim->sto_xyz = m;
    }
    nifti_image_write(nim);
    nifti_image_free(nim);
}

void write_metaimage_oriented(const std::string& path, const StoredGrid& g) {
    std::ostringstream h;
    h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n";
    h << "TransformMatrix =";
    for (int a = 0; a < 3; ++a)
        for (int r = 0; r < 3; ++r) h << " " << g.space.directions[a][r];
    h << "\nOffset = " << g.space.origin.x << " " << g.space.origin.y << " " << g.space.origin.z << "\n";
    h << "ElementSpacing = " << g.spacing.x << " " << g.spacing.y << " " << g.spacing.z << "\n";
    h << "DimSize = " << g.dims.x << " " << g.dims.y << " " << g.dims.z << "\n";
    h << "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
    std::string bytes = h.str();
    bytes.append(reinterpret_cast<const char*>(g.values.data()), g.values.size() * sizeof(float));
    write_file(path, bytes);
}

void write_dicom_oriented(const std::string& folder, const StoredGrid& g) {
    SliceSpec spec;
    spec.columns = g.dims.x;
    spec.rows = g.dims.y;
    spec.series_uid = new_series_uid();
    const glm::dvec3 row = g.space.directions[0], column = g.space.directions[1];
    const double cosines[6] = {row.x, row.y, row.z, column.x, column.y, column.z};
    spec.cosines = cosines;
    spec.column_spacing = g.spacing.x;
    spec.row_spacing = g.spacing.y;
    spec.slice_spacing = g.spacing.z;
    const std::size_t slice = std::size_t(g.dims.x) * g.dims.y;
    for (int k = 0; k < g.dims.z; ++k) {
        spec.position = g.space.world_from_grid({0.0, 0.0, k * g.spacing.z});
        const std::vector<double> values(g.values.begin() + std::ptrdiff_t(k * slice),
                                         g.values.begin() + std::ptrdiff_t((k + 1) * slice));
        // File names against slice order, so only the position sort gets it right.
        write_slice(folder + "/IM" + std::to_string(1000 - k) + ".dcm", spec, values);
    }
}

}  // namespace vs::test
