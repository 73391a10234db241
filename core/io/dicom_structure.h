// Walks a DICOM file's element structure before GDCM parses it: GDCM asserts (aborts the
// process) on some damaged headers, so a file is only handed to it once every length fits.
#pragma once

#include <cstdint>
#include <string>

#include "core/io/loader_support.h"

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

// Fails (naming `file`) when `bytes` of decoded pixels cannot come out of it: more than the
// file holds when the pixels are stored as they are, more than compression can reach when they
// (`encapsulated`) or the whole data set (`deflated`) are compressed. Checked before the pixel
// buffer is allocated, so a tiny file claiming a huge image is refused at once.
void check_pixel_room(const LoadContext& ctx, const std::string& file, std::uintmax_t bytes, bool encapsulated,
                      bool deflated);

}  // namespace vs::io
