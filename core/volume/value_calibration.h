// What a file states its voxel values measure (core/README.md, Loading): Hounsfield units,
// some other unit, a rescale without a unit, or nothing; map choice believes a statement over a
// guess from the value range.
#pragma once

#include <string>

namespace vs {

enum class StatedUnits {
    not_stated,  // the file says nothing: units are guessed from modality and value range
    rescaled,    // the file rescales its stored values (NIfTI scl_slope/scl_inter) but names no unit
    hounsfield,  // the file states HU (DICOM CT with a rescale, RescaleType HU, NRRD sample units HU, ...)
    other,       // the file states values that are not HU (an MR rescale, NRRD sample units mm^2/s, ...)
};

struct ValueCalibration {
    StatedUnits units = StatedUnits::not_stated;
    // Where the file says it, for the user: "DICOM RescaleIntercept -1024, RescaleSlope 1, Modality CT".
    std::string statement;
    bool operator==(const ValueCalibration&) const = default;
};

}  // namespace vs
