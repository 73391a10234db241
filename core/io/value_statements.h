// What each format's header states its values measure, turned into the volume's ValueCalibration
// (core/README.md, Loading). Plain fields in, no format library here: the readers pass them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/volume/value_calibration.h"

namespace vs::io {

// DICOM: whether RescaleIntercept/RescaleSlope are stated (or GDCM found a non-identity rescale),
// their values, RescaleType and Modality, as the first file of the series has them.
struct DicomValueTags {
    bool has_rescale = false;
    double slope = 1.0, intercept = 0.0;
    std::string rescale_type, modality;
};
// A rescale (the Modality LUT) makes CT values HU (PS3.3 C.8.2.1: RescaleType is HU unless
// stated); RescaleType HU says so for any modality; a rescale of another modality (MR, PT) or
// another RescaleType (not US, "unspecified") gives values that are not HU; a rescale with no
// modality names no unit; neither states nothing.
ValueCalibration dicom_calibration(const DicomValueTags& tags);

// NIfTI: intent_name "HU" (or "Hounsfield") states HU; any other intent code (a statistic, labels,
// vectors) values that are not HU; an applied scl_slope/scl_inter alone a rescale without a unit,
// since NIfTI names no modality.
ValueCalibration nifti_calibration(const std::string& intent_name, int intent_code, bool scaled, double slope,
                                   double intercept);

// NRRD: the "sample units" field, else a key/value pair named for the values' units ("units:=HU").
// HU (or Hounsfield) states HU, any other unit values that are not HU; neither states nothing.
ValueCalibration nrrd_calibration(const std::string& sample_units,
                                  const std::vector<std::pair<std::string, std::string>>& key_values);

}  // namespace vs::io
