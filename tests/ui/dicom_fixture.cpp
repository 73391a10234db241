// The synthetic DICOM series: GDCM's ImageWriter with the image plane module a reader needs.
#include "dicom_fixture.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <gdcmAttribute.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmUIDGenerator.h>

namespace vs::testing {

void write_dicom_series(const std::string& folder, int slices) {
    std::filesystem::create_directories(folder);
    gdcm::UIDGenerator uids;
    const std::string series_uid = uids.Generate();
    const int n = 16;
    for (int k = 0; k < slices; ++k) {
        gdcm::ImageWriter writer;
        gdcm::Image& image = writer.GetImage();
        image.SetNumberOfDimensions(3);
        image.SetDimension(0, unsigned(n));
        image.SetDimension(1, unsigned(n));
        image.SetDimension(2, 1);
        image.SetPixelFormat(gdcm::PixelFormat::INT16);
        image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
        image.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
        const double origin[3] = {0.0, 0.0, double(k)};
        image.SetOrigin(origin);
        const double axial[6] = {1, 0, 0, 0, 1, 0};
        image.SetDirectionCosines(axial);
        for (unsigned d = 0; d < 3; ++d) image.SetSpacing(d, 1.0);
        std::vector<std::int16_t> values(std::size_t(n) * n, 0);
        for (int j = 4; j < 12; ++j)
            for (int i = 4; i < 12; ++i) values[std::size_t(j) * n + i] = 1000;
        gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
        pixels.SetByteValue(reinterpret_cast<const char*>(values.data()), std::uint32_t(values.size() * 2));
        image.SetDataElement(pixels);
        gdcm::DataSet& ds = writer.GetFile().GetDataSet();
        gdcm::Attribute<0x0008, 0x0016> sop_class;
        sop_class.SetValue(gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage));
        ds.Replace(sop_class.GetAsDataElement());
        gdcm::Attribute<0x0008, 0x0060> modality;
        modality.SetValue("CT");
        ds.Replace(modality.GetAsDataElement());
        gdcm::Attribute<0x0020, 0x000e> series;
        series.SetValue(series_uid);
        ds.Replace(series.GetAsDataElement());
        const std::string path = folder + "/IM" + std::to_string(k + 1) + ".dcm";
        writer.SetFileName(path.c_str());
        if (!writer.Write()) throw std::runtime_error("GDCM could not write " + path);
    }
}

}  // namespace vs::testing
