// Tiny synthetic DICOM series for the UI tests, written with GDCM.
#pragma once

#include <string>

namespace vs::testing {

// Writes `slices` axial CT slices of 16 x 16 int16 values (a bright square in the middle) into
// `folder` as IM1.dcm, IM2.dcm, ... with positions 1 mm apart.
void write_dicom_series(const std::string& folder, int slices);

// Writes a 24 x 24 x 12 CT series that states its rescale (RescaleIntercept -1024, slope 1) and
// holds no air: soft tissue at 40 HU, a bone ball up to 2000 HU and one voxel at 0 HU.
void write_calibrated_ct_series(const std::string& folder);

}  // namespace vs::testing
