// Walks a DICOM file's element structure before GDCM parses it: GDCM asserts (aborts the
// process) on some damaged headers, so a file is only handed to it once every length fits.
#pragma once

#include <string>

namespace vs::io {

struct DicomStructure {
    bool part10 = false;       // a 128-byte preamble followed by "DICM"
    bool has_pixel_data = false;  // a top-level PixelData (7FE0,0010) element
    std::string problem;       // empty when the structure is sound
};

// Checks the preamble, the file meta group (explicit VR little endian, with a
// TransferSyntaxUID) and, unless the data set is deflated, every element, item and fragment
// of the data set: tags, VRs and lengths that fit inside the file and the enclosing sequence.
DicomStructure check_dicom_structure(const std::string& file);

}  // namespace vs::io
