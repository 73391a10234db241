// One synthetic DICOM slice through GDCM's ImageWriter (ImagePositionPatient,
// ImageOrientationPatient, PixelSpacing, RescaleSlope/Intercept, Modality CT).
#include "dicom_slice_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <gdcmAttribute.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>
#include <gdcmUIDGenerator.h>

namespace vs::test {

void write_slice(const std::string& path, const SliceSpec& spec, const std::vector<double>& values) {
    static const double kAxial[6] = {1, 0, 0, 0, 1, 0};
    gdcm::ImageWriter writer;
    gdcm::Image& image = writer.GetImage();
    // Three dimensions (depth 1): with two, GDCM keeps only x and y of the origin.
    image.SetNumberOfDimensions(3);
    image.SetDimension(2, 1);
    image.SetDimension(0, unsigned(spec.columns));
    image.SetDimension(1, unsigned(spec.rows));
    image.SetPixelFormat(spec.unsigned_pixels ? gdcm::PixelFormat::UINT16 : gdcm::PixelFormat::INT16);
    image.SetPhotometricInterpretation(spec.monochrome1 ? gdcm::PhotometricInterpretation::MONOCHROME1
                                                        : gdcm::PhotometricInterpretation::MONOCHROME2);
    image.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    const double origin[3] = {spec.position.x, spec.position.y, spec.position.z};
    image.SetOrigin(origin);
    image.SetDirectionCosines(spec.cosines ? spec.cosines : kAxial);
    image.SetSpacing(0, spec.column_spacing);
    image.SetSpacing(1, spec.row_spacing);
    image.SetSpacing(2, spec.slice_spacing);
    image.SetSlope(spec.slope);
    image.SetIntercept(spec.intercept);
    // Little-endian 16-bit words, as the transfer syntax says.
    std::vector<char> bytes;
    bytes.reserve(values.size() * 2);
    for (double v : values) {
        const auto s = spec.unsigned_pixels ? std::uint16_t(std::clamp(std::lround(v), 0L, 65535L))
                                            : std::uint16_t(std::int16_t(std::clamp(std::lround(v), -32768L, 32767L)));
        bytes.push_back(char(s & 0xff));
        bytes.push_back(char(s >> 8));
    }
    gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
    pixels.SetByteValue(bytes.data(), uint32_t(bytes.size()));
    image.SetDataElement(pixels);

    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    gdcm::Attribute<0x0008, 0x0016> sop_class;  // CT Image Storage: the image plane module is kept
    sop_class.SetValue(gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage));
    ds.Replace(sop_class.GetAsDataElement());
    if (!spec.modality.empty()) {
        gdcm::Attribute<0x0008, 0x0060> modality;
        modality.SetValue(spec.modality);
        ds.Replace(modality.GetAsDataElement());
    }
    gdcm::Attribute<0x0020, 0x000e> series;
    series.SetValue(spec.series_uid);
    ds.Replace(series.GetAsDataElement());
    writer.SetFileName(path.c_str());
    if (!writer.Write()) throw std::runtime_error("GDCM could not write " + path);
    const bool identity = spec.slope == 1.0 && spec.intercept == 0.0;
    const bool rescale_edits = spec.rescale_tags == identity || !spec.rescale_type.empty();
    if (spec.raw_position.empty() && spec.raw_orientation.empty() && !rescale_edits) return;
    // Edited after the image writer: it replaces a degenerate orientation by the identity, and
    // states a rescale exactly when it is not the identity, so damaged plane tags, a stated
    // identity rescale or a left-out rescale are written into the file read back.
    gdcm::Reader reader;
    reader.SetFileName(path.c_str());
    if (!reader.Read()) throw std::runtime_error("GDCM could not read back " + path);
    gdcm::DataSet& stored = reader.GetFile().GetDataSet();
    const auto replace = [&stored](gdcm::Tag tag, std::string text) {
        if (text.empty()) return;
        if (text.size() % 2) text += ' ';  // DICOM values have even lengths
        gdcm::DataElement element(tag);
        element.SetVR(gdcm::VR::DS);
        element.SetByteValue(text.data(), uint32_t(text.size()));
        stored.Replace(element);
    };
    replace(gdcm::Tag(0x0020, 0x0032), spec.raw_position);
    replace(gdcm::Tag(0x0020, 0x0037), spec.raw_orientation);
    if (!spec.rescale_tags) {
        stored.Remove(gdcm::Tag(0x0028, 0x1052));
        stored.Remove(gdcm::Tag(0x0028, 0x1053));
    } else if (identity) {
        gdcm::Attribute<0x0028, 0x1052> intercept{0.0};
        gdcm::Attribute<0x0028, 0x1053> slope{1.0};
        stored.Replace(intercept.GetAsDataElement());
        stored.Replace(slope.GetAsDataElement());
    }
    if (!spec.rescale_type.empty()) {
        gdcm::Attribute<0x0028, 0x1054> type;
        type.SetValue(spec.rescale_type);
        stored.Replace(type.GetAsDataElement());
    }
    gdcm::Writer rewriter;
    rewriter.SetFile(reader.GetFile());
    rewriter.SetFileName(path.c_str());
    if (!rewriter.Write()) throw std::runtime_error("GDCM could not rewrite " + path);
}

std::string new_series_uid() {
    gdcm::UIDGenerator generator;
    return generator.Generate();
}

}  // namespace vs::test
