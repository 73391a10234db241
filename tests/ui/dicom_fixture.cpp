// The synthetic DICOM series for the Open dialog's test, through the io tests' slice writer.
#include "dicom_fixture.h"

#include <filesystem>
#include <vector>

#include "io/dicom_slice_writer.h"

namespace vs::testing {

void write_dicom_series(const std::string& folder, int slices) {
    std::filesystem::create_directories(folder);
    test::SliceSpec spec;
    spec.columns = spec.rows = 16;
    spec.column_spacing = spec.row_spacing = 1.0;
    spec.series_uid = test::new_series_uid();
    std::vector<double> values(16 * 16, 0.0);
    for (int j = 4; j < 12; ++j)
        for (int i = 4; i < 12; ++i) values[std::size_t(j) * 16 + i] = 1000.0;
    for (int k = 0; k < slices; ++k) {
        spec.position = {0.0, 0.0, double(k)};
        test::write_slice(folder + "/IM" + std::to_string(k + 1) + ".dcm", spec, values);
    }
}

}  // namespace vs::testing
