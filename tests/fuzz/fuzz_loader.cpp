// libFuzzer harness for the volume header parsers: each input is saved as a file of one
// format (VSEEDS_FUZZ_FORMAT: "nrrd", "nii", "mha", "dcm", "tif") and loaded, through the
// format library's own parse (teem, nifticlib, GDCM, OpenImageIO); only VolumeLoadError may come out.
// Format "layout" fuzzes parse_raw_layout() on the input text instead.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "core/io/load_volume.h"
#include "fuzz_scratch.h"

#ifndef VSEEDS_FUZZ_FORMAT
#error "build with -DVSEEDS_FUZZ_FORMAT=\"nrrd\" (or nii, mha, dcm, tif, layout)"
#endif

namespace {

const std::string& input_path() {
    static const std::string path = vs::fuzz::scratch_input_stem() + "." VSEEDS_FUZZ_FORMAT;
    return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string format = VSEEDS_FUZZ_FORMAT;
    try {
        if (format == "layout") {
            vs::parse_raw_layout(std::string(reinterpret_cast<const char*>(data), size));
        } else {
            {
                std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
                out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
            }
            vs::load_volume(input_path());
        }
    } catch (const vs::VolumeLoadError&) {
        // the expected answer to a bad file
    }
    return 0;
}
