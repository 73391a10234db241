// A DICOM slice's image plane and rescale tags as the file stores them, read apart from GDCM's
// image reader.
#pragma once

#include <optional>
#include <string>

#include <gdcmFile.h>
#include <gdcmTag.h>
#include <glm/vec3.hpp>

namespace vs::io {

// A tag's value as text, trailing blanks and NULs removed.
std::string dicom_tag_string(const gdcm::File& file, gdcm::Tag tag);

// What a header-only read finds (GDCM's image reader keeps none of it, gives a default for a
// position it cannot parse and the identity for a degenerate orientation).
struct DicomPlaneTags {
    std::string modality;          // Modality (0008,0060)
    bool has_rescale = false;      // RescaleIntercept or RescaleSlope is in the file
    std::string rescale_type;      // RescaleType (0028,1054): HU, US (unspecified), ...
    bool has_orientation = false;  // ImageOrientationPatient, or the functional groups
    bool has_position = false;     // ImagePositionPatient, or the per-frame functional groups
    // ImageOrientationPatient's row and column made unit length (a zero one stays zero), when
    // the tag holds six finite numbers.
    std::optional<glm::dvec3> row, column;
    std::string bad_position;  // the stored ImagePositionPatient when it is not three finite numbers
    // Without a position: SpacingBetweenSlices, else SliceThickness, when positive.
    std::optional<double> slice_gap;
};
DicomPlaneTags read_plane_tags(const std::string& file);

}  // namespace vs::io
