// A tiny synthetic DICOM series for the Open dialog's test, written with GDCM.
#pragma once

#include <string>

namespace vs::testing {

// Writes `slices` axial CT slices of 16 x 16 int16 values (a bright square in the middle) into
// `folder` as IM1.dcm, IM2.dcm, ... with positions 1 mm apart.
void write_dicom_series(const std::string& folder, int slices);

}  // namespace vs::testing
