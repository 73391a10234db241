// The format fixtures the loader tests write (format_writer_helpers.h).
#include "format_writer_helpers.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>

namespace vs::test {

double offset_for(ScalarType type) {
    return (type == ScalarType::i8 || type == ScalarType::i16 || type == ScalarType::i32 ||
            type == ScalarType::f32 || type == ScalarType::f64) ? -60.0 : 0.0;
}

void save_with_teem(const std::string& path, const Grid& grid, ScalarType type, double offset,
                    const NrrdWrite& how) {
    // teem's writer records io->endian but writes memory as it is (unu swaps beforehand), so
    // the samples are laid out in the byte order the header will declare.
    auto samples = test::encode_samples(grid.values(offset), type, how.endian == airEndianBig);
    Nrrd* nrrd = nrrdNew();
    size_t sizes[3] = {size_t(grid.nx), size_t(grid.ny), size_t(grid.nz)};
    ASSERT_EQ(nrrdWrap_nva(nrrd, samples.data(), teem_type(type), 3, sizes), 0);
    if (how.space_directions) {
        nrrdSpaceSet(nrrd, nrrdSpaceRightAnteriorSuperior);
        // Oblique (perpendicular) axes: only the vectors' norms (0.5, 1.5, 2.5) are the grid
        // spacing. Sheared ones are refused (orientation_headers_test.cpp).
        const double dirs[3][3] = {{0.3, 0.4, 0.0}, {-1.2, 0.9, 0.0}, {0.0, 0.0, 2.5}};
        for (int a = 0; a < 3; ++a)
            for (int c = 0; c < 3; ++c) nrrd->axis[a].spaceDirection[c] = dirs[a][c];
    } else {
        nrrdAxisInfoSet_va(nrrd, nrrdAxisInfoSpacing, 0.5, 1.5, 2.5);
    }
    NrrdIoState* io = nrrdIoStateNew();
    io->encoding = how.encoding;
    io->endian = how.endian;
    const int status = nrrdSave(path.c_str(), nrrd, io);
    nrrdIoStateNix(io);
    nrrdNix(nrrd);  // the samples are ours
    ASSERT_EQ(status, 0) << biffGetDone(NRRD);
}

void write_with_nifticlib(const std::string& path, const Grid& grid, ScalarType type, double offset,
                          const NiftiWrite& how) {
    const int64_t dims[8] = {3, grid.nx, grid.ny, grid.nz, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, nifti_datatype(type), 1);
    ASSERT_NE(nim, nullptr);
    ASSERT_EQ(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
    nim->nifti_type = how.file_type;  // after set_filenames, which guesses a type from the name
    const auto samples = test::encode_samples(how.values.empty() ? grid.values(offset) : how.values, type,
                                              std::endian::native == std::endian::big);
    std::memcpy(nim->data, samples.data(), samples.size());
    nim->dx = nim->pixdim[1] = how.pixdim.x;
    nim->dy = nim->pixdim[2] = how.pixdim.y;
    nim->dz = nim->pixdim[3] = how.pixdim.z;
    nim->scl_slope = how.slope;
    nim->scl_inter = how.intercept;
    if (how.file_type == NIFTI_FTYPE_NIFTI2_1) {
        // Debian's nifticlib 3.0.1 computes a data offset of 0 for single-file NIfTI-2 and
        // overwrites its own header, so the header comes from nifticlib's converter and the
        // file is assembled here: 540-byte header, 4-byte extension flag, data at 544.
        nim->iname_offset = 544;
        nifti_2_header header{};
        ASSERT_EQ(nifti_convert_nim2n2hdr(nim, &header), 0);
        std::vector<unsigned char> bytes(544 + samples.size(), 0);
        std::memcpy(bytes.data(), &header, sizeof header);
        std::memcpy(bytes.data() + 544, samples.data(), samples.size());
        const bool gzip = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
        test::write_file(path, gzip ? test::compress(bytes, true) : bytes);
    } else {
        nifti_image_write(nim);
    }
    nifti_image_free(nim);
    ASSERT_TRUE(std::filesystem::exists(path)) << "nifticlib did not write " << path;
}

void write_series_with_nifticlib(const std::string& path, const Grid& grid, int frames, int axis) {
    std::int64_t dims[8] = {axis, grid.nx, grid.ny, grid.nz, 1, 1, 1, 1};
    dims[axis] = frames;
    nifti_image* nim = nifti_make_new_nim(dims, DT_FLOAT32, 1);
    ASSERT_NE(nim, nullptr);
    ASSERT_EQ(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
    const std::vector<double> values = grid.values();
    auto* data = static_cast<float*>(nim->data);
    for (int t = 0; t < frames; ++t)
        for (std::size_t n = 0; n < values.size(); ++n) data[std::size_t(t) * values.size() + n] = float(values[n] + 100.0 * t);
    nifti_image_write(nim);
    nifti_image_free(nim);
}

const char* met_type(ScalarType type) {
    switch (type) {
        case ScalarType::u8: return "MET_UCHAR";
        case ScalarType::i8: return "MET_CHAR";
        case ScalarType::u16: return "MET_USHORT";
        case ScalarType::i16: return "MET_SHORT";
        case ScalarType::u32: return "MET_UINT";
        case ScalarType::i32: return "MET_INT";
        case ScalarType::f32: return "MET_FLOAT";
        case ScalarType::f64: return "MET_DOUBLE";
    }
    return "?";
}

std::string header_text(const Grid& grid, ScalarType type, bool big_endian, bool compressed,
                        const std::string& data_file, std::size_t compressed_size) {
    std::string text = "ObjectType = Image\nNDims = 3\nBinaryData = True\n";
    text += std::string("BinaryDataByteOrderMSB = ") + (big_endian ? "True" : "False") + "\n";
    text += std::string("CompressedData = ") + (compressed ? "True" : "False") + "\n";
    if (compressed && compressed_size > 0) text += "CompressedDataSize = " + std::to_string(compressed_size) + "\n";
    text += "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = 0 0 0\n";
    text += "ElementSpacing = 0.5 0.75 3\n";
    text += "DimSize = " + std::to_string(grid.nx) + " " + std::to_string(grid.ny) + " " +
            std::to_string(grid.nz) + "\n";
    text += std::string("ElementType = ") + met_type(type) + "\n";
    text += "ElementDataFile = " + data_file + "\n";
    return text;
}

std::string write_metaimage(const test::TempDir& dir, const std::string& stem, const Grid& grid,
                            ScalarType type, double offset, bool big_endian, bool compressed,
                            bool detached) {
    const auto raw = test::encode_samples(grid.values(offset), type, big_endian);
    const auto data = compressed ? test::compress(raw, false) : raw;
    if (detached) {
        const std::string data_name = stem + (compressed ? ".zraw" : ".raw");
        test::write_file(dir.file(data_name), data);
        const std::string path = dir.file(stem + ".mhd");
        test::write_file(path, header_text(grid, type, big_endian, compressed, data_name, data.size()));
        return path;
    }
    const std::string path = dir.file(stem + ".mha");
    const std::string text = header_text(grid, type, big_endian, compressed, "LOCAL", data.size());
    std::vector<unsigned char> bytes(text.begin(), text.end());
    bytes.insert(bytes.end(), data.begin(), data.end());
    test::write_file(path, bytes);
    return path;
}

void for_each_metaimage(const TempDir& dir, const Grid& grid,
                        const std::function<void(const std::string& path, ScalarType type)>& visit) {
    for (ScalarType type : all_scalar_types())
        for (bool big_endian : {false, true})
            for (bool compressed : {false, true})
                for (bool detached : {false, true}) {
                    const std::string stem = std::string(scalar_type_name(type)) + (big_endian ? "_be" : "_le") +
                                             (compressed ? "_z" : "") + (detached ? "_d" : "");
                    visit(write_metaimage(dir, stem, grid, type, offset_for(type), big_endian, compressed, detached),
                          type);
                }
}

OIIO::TypeDesc oiio_type(ScalarType type) {
    switch (type) {
        case ScalarType::u8: return OIIO::TypeDesc::UINT8;
        case ScalarType::i8: return OIIO::TypeDesc::INT8;
        case ScalarType::u16: return OIIO::TypeDesc::UINT16;
        case ScalarType::i16: return OIIO::TypeDesc::INT16;
        case ScalarType::u32: return OIIO::TypeDesc::UINT32;
        case ScalarType::i32: return OIIO::TypeDesc::INT32;
        case ScalarType::f32: return OIIO::TypeDesc::FLOAT;
        case ScalarType::f64: return OIIO::TypeDesc::DOUBLE;
    }
    return OIIO::TypeDesc::UNKNOWN;
}

std::vector<unsigned char> slice_samples(const Grid& grid, int k, ScalarType type, double offset) {
    std::vector<double> values;
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) values.push_back(grid.value(i, j, k) + offset);
    return test::encode_samples(values, type, std::endian::native == std::endian::big);
}

void write_multipage_tiff(const std::string& path, const Grid& grid, ScalarType type, double offset) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->supports("multiimage"));
    std::vector<OIIO::ImageSpec> specs(std::size_t(grid.nz), OIIO::ImageSpec(grid.nx, grid.ny, 1, oiio_type(type)));
    ASSERT_TRUE(out->open(path, grid.nz, specs.data())) << out->geterror();
    for (int k = 0; k < grid.nz; ++k) {
        if (k > 0) {
            ASSERT_TRUE(out->open(path, specs[std::size_t(k)], OIIO::ImageOutput::AppendSubimage));
        }
        ASSERT_TRUE(out->write_image(oiio_type(type), slice_samples(grid, k, type, offset).data()))
            << out->geterror();
    }
    out->close();
}

void write_image(const std::string& path, int width, int height, ScalarType type,
                 const std::vector<unsigned char>& samples, int channels) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << path;
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(width, height, channels, oiio_type(type))));
    ASSERT_TRUE(out->write_image(oiio_type(type), samples.data())) << out->geterror();
    out->close();
}

}  // namespace vs::test
