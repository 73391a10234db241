// The synthetic DICOM series of the UI tests, through the io tests' slice writer.
#include "dicom_fixture.h"

#include <cmath>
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

void write_calibrated_ct_series(const std::string& folder) {
    std::filesystem::create_directories(folder);
    constexpr int kN = 24, kSlices = 12;
    test::SliceSpec spec;
    spec.columns = spec.rows = kN;
    spec.column_spacing = spec.row_spacing = spec.slice_spacing = 1.0;
    spec.intercept = -1024.0;
    spec.series_uid = test::new_series_uid();
    for (int k = 0; k < kSlices; ++k) {
        std::vector<double> stored;
        for (int j = 0; j < kN; ++j)
            for (int i = 0; i < kN; ++i) {
                const double r = std::hypot(i - 11.5, j - 11.5, 2.0 * (k - 5.5));
                const double hu = i == 0 && j == 0 && k == 0 ? 0.0 : r < 8.0 ? 2000.0 - 100.0 * r : 40.0;
                stored.push_back(hu - spec.intercept);
            }
        spec.position = {0.0, 0.0, double(k)};
        test::write_slice(folder + "/IM" + std::to_string(k + 1) + ".dcm", spec, stored);
    }
}

}  // namespace vs::testing
