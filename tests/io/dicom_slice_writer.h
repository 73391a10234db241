// One synthetic DICOM slice written with GDCM's ImageWriter, with the image plane module a
// reader needs: the one writer the io and ui tests build their series from.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vs::test {

struct SliceSpec {
    int columns = 5, rows = 4;
    glm::dvec3 position{0.0};
    const double* cosines = nullptr;  // row then column direction; axial when null
    double slope = 1.0, intercept = 0.0;
    std::string series_uid;
    bool monochrome1 = false;
    // Unequal by default, so a reader that swaps rows and columns is caught.
    double column_spacing = 0.7, row_spacing = 0.6, slice_spacing = 1.0;
    // When set, the text stored as ImagePositionPatient / ImageOrientationPatient in place of
    // what GDCM writes (which replaces a degenerate orientation by the identity): damaged headers.
    std::string raw_position, raw_orientation;
    // false: the file is written without RescaleIntercept and RescaleSlope (as some exports are).
    bool rescale_tags = true;
    std::string rescale_type;       // RescaleType (0028,1054) when not empty
    std::string modality = "CT";    // Modality (0008,0060); empty leaves it out
    bool unsigned_pixels = false;   // uint16 stored values instead of int16
};

// `values` (rows x columns, row-major; the stored values, rounded to int16 or uint16) as a slice
// at `path`, CT unless the spec says otherwise. Throws
// std::runtime_error when GDCM cannot write it.
void write_slice(const std::string& path, const SliceSpec& spec, const std::vector<double>& values);

std::string new_series_uid();

}  // namespace vs::test
